"""Finding and reading the package's files: its data folders (config/, urdf/) in the checkout or in
an installed package (share/hrc_tree/…), and YAML files read with errors that name the file."""

import os
from typing import Any

import yaml

from hrc_tree.tree import TreeError


def share_file(*parts: str) -> str:
    """A file of one of the package's data folders, e.g. share_file("urdf", "baxter.urdf"): the
    checkout's, or the installed package's (share/hrc_tree/<folder>/…); '' when neither has it."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [os.path.join(here, "..", "..", *parts)]
    parent = here
    while os.path.dirname(parent) != parent:
        parent = os.path.dirname(parent)
        candidates.append(os.path.join(parent, "share", "hrc_tree", *parts))
    return next((os.path.normpath(c) for c in candidates if os.path.exists(c)), "")


def config_file(*parts: str) -> str:
    """A file of the package's config/ folder, e.g. config_file("scenarios", "paper.yaml"); '' when
    neither the checkout nor an installed package has it."""
    return share_file("config", *parts)


def default_config(*parts: str) -> str:
    """config_file(*parts) for a default that must exist: a TreeError naming it when it does not."""
    path = config_file(*parts)
    if not path:
        raise TreeError(os.path.join("config", *parts), "",
                        "not found in the checkout nor in an installed hrc_tree (share/hrc_tree/config): "
                        "give the file as a parameter")
    return path


def read_text(path: str, kind: str) -> str:
    """The text of a UTF-8 file (a byte-order mark, as spreadsheets write, is skipped); a file that
    cannot be read or is not text raises TreeError naming it (`kind`: what it should be, "YAML")."""
    try:
        with open(path, "r", encoding="utf-8-sig") as stream:
            return stream.read()
    except OSError as err:
        raise TreeError(path, "", "cannot read the file (%s)" % (err.strerror or err)) from None
    except UnicodeDecodeError as err:
        raise TreeError(path, "", "not a text %s file (byte 0x%02x at offset %d is not UTF-8)"
                        % (kind, err.object[err.start], err.start)) from None


def read_yaml(path: str) -> Any:
    """Parse a YAML file; unreadable or malformed files raise TreeError naming the file."""
    text = read_text(path, "YAML")
    try:
        return yaml.safe_load(text)
    except RecursionError:
        raise TreeError(path, "", "nested too deeply to read") from None
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = " at line %d, column %d" % (mark.line + 1, mark.column + 1) if mark else ""
        raise TreeError(path, "", "not valid YAML%s: %s" % (where, getattr(err, "problem", err))) from None
