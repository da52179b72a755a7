# hrc_tree: make setup | build | lint | test | demo | clean
# Works from anywhere (make -C <repo> ...); everything lands in build/ (venv, catkin workspace, outputs).
ROOT := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
ENV := tools/with-env
SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c

.PHONY: demo test setup build lint clean

setup:
	cd $(ROOT) && tools/setup.sh

build: setup
	cd $(ROOT) && tools/build.sh

# Linted through build/ws/src/hrc_tree so the directory has the package's name.
lint: build
	cd $(ROOT) && $(ENV) catkin_lint -W2 --strict build/ws/src/hrc_tree

test: lint
	cd $(ROOT) && HYPOTHESIS_PROFILE=ci $(ENV) python -m pytest test/unit -q
	cd $(ROOT) && tools/rostests.sh
	cd $(ROOT) && $(ENV) python -m pytest test/system -q -rs

demo: build
	cd $(ROOT) && tools/demo.sh

clean:
	rm -rf $(ROOT)/build $(ROOT)/.hypothesis $(ROOT)/.pytest_cache
