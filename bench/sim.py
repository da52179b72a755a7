#!/usr/bin/env python3
"""Benchmark of the simulator (hrc_tree.sim): real-time factor of the PyBullet world.

Runs the world headless with the robot doing pick-and-places (the pick_place node's plans, run
in-process by hrc_tree.sim.direct_arm), for a span of sim time: physics
only, then with the camera rendered at 320×240 and 640×480, 15 and 30 Hz of sim time. The peer,
measured in the same run: the same world with Rethink's official Baxter model (meshes) in place
of the package's, when ../shared/reference/baxter_description is there. Prints figures, asserts
nothing. Usage:
    tools/with-env python bench/sim.py [--quick] [--json] [--seconds S] [--urdf FILE] [--no-peer]
"""

import argparse
import json
import os
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

try:
    import hrc_tree  # noqa: F401
except ImportError:  # run from a checkout: use src/ next to bench/
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))
from hrc_tree.sim.direct_arm import DirectArm  # noqa: E402
from hrc_tree.sim.scene import load_scene  # noqa: E402
from hrc_tree.sim.world import World  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from arguments import positive_float  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
REFERENCE = ROOT.parent / "shared" / "reference" / "baxter_description" / "urdf" / "baxter.urdf"
CAMERAS = [(320, 240, 15.0), (320, 240, 30.0), (640, 480, 15.0), (640, 480, 30.0)]


def real_time_factor(urdf: str, seconds: float, camera: Optional[Sequence[float]]) -> Dict[str, Any]:
    """Sim seconds per wall second of `seconds` of sim time (the robot picking and placing)."""
    scene = load_scene()
    if camera is not None:
        scene = replace(scene, camera=replace(scene.camera, width=int(camera[0]), height=int(camera[1]),
                                              rate=float(camera[2])))
    world = World(scene, urdf=urdf)
    pick = DirectArm(world)
    order = [name for name in ("cup", "apple", "teapot", "burger") if name in scene.objects]
    period = 1.0 / scene.camera.rate
    next_frame = 0.0
    frames = 0
    render_time = 0.0
    start = time.perf_counter()
    while world.time < seconds:
        if pick.job is None and order:
            pick.start(order.pop(0))
        pick.update(world.dt)
        world.step()
        if camera is not None and world.time >= next_frame:
            t0 = time.perf_counter()
            world.render()
            render_time += time.perf_counter() - t0
            frames += 1
            next_frame += period
    wall = time.perf_counter() - start
    world.close()
    return {"rtf": world.time / wall, "wall_s": wall, "sim_s": world.time, "frames": frames,
            "ms_per_frame": 1000.0 * render_time / frames if frames else None,
            "ms_per_step": 1000.0 * (wall - render_time) / (world.time / world.dt)}


def main(argv: Optional[List[str]] = None) -> int:
    """Print the real-time factors."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="5 s of sim time, two camera settings")
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--seconds", type=positive_float, help="sim time per setting (20; 5 with --quick)")
    parser.add_argument("--urdf", default="", help="the peer model (default: Rethink's, when present)")
    parser.add_argument("--no-peer", action="store_true", help="the package's model only")
    args = parser.parse_args(argv)
    seconds = args.seconds or (5.0 if args.quick else 20.0)
    cameras = CAMERAS[:1] if args.quick else CAMERAS
    peer = "" if args.no_peer else args.urdf or (str(REFERENCE) if REFERENCE.exists() else "")
    models = [("hrc_tree", "")] + ([("official", peer)] if peer else [])
    rows = []
    for model, urdf in models:
        for camera in [None] + cameras:
            row = real_time_factor(urdf, seconds, camera)
            row.update(model=model, camera="off" if camera is None else "%d×%d @ %g Hz" % tuple(camera))
            rows.append(row)
    if args.json:
        print(json.dumps({"seconds": seconds, "load": os.getloadavg()[0], "rows": rows}, indent=1))
        return 0
    print("simulator real-time factor (sim s / wall s), %g s of sim time each, the robot picking and placing;"
          " load %.2f" % (seconds, os.getloadavg()[0]))
    print("%-9s %-18s %8s %10s %10s" % ("model", "camera", "RTF", "ms/step", "ms/frame"))
    for row in rows:
        print("%-9s %-18s %8.2f %10.3f %10s" % (row["model"], row["camera"], row["rtf"], row["ms_per_step"],
                                                "-" if row["ms_per_frame"] is None else "%.1f" % row["ms_per_frame"]))
    if len(models) > 1:
        for ours, theirs in zip(rows[:len(rows) // 2], rows[len(rows) // 2:]):
            print("ratio hrc_tree / official RTF, camera %s: %.2f×" % (ours["camera"], ours["rtf"] / theirs["rtf"]))
    off = rows[0]["rtf"]
    small = next((r["rtf"] for r in rows if r["model"] == "hrc_tree" and r["camera"] == "320×240 @ 15 Hz"), None)
    print("aim physics only >= 10×: %s (%.1f×)" % ("met" if off >= 10 else "NOT met", off))
    if small is not None:
        print("aim camera 320×240 @ 15 Hz >= 1× (the world alone here): %s (%.2f×)"
              % ("met" if small >= 1 else "NOT met", small))
    return 0


if __name__ == "__main__":
    sys.exit(main())
