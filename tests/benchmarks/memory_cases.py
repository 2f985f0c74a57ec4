#!/usr/bin/python3
"""Peak resident memory of `dqanim` on the memory cases of docs/robustness.md, one process each.

    /usr/bin/python3 tests/benchmarks/memory_cases.py [--binary build/default/tools/dqanim]
        [--only CASE ...] [--size CASE=N ...] [--env NAME=VALUE ...]

Each case's inputs are made in a fresh temporary folder by tests/bad_inputs/make_memory_cases.py
(sparse files where only the size matters), in a process of its own; the command runs there and its peak resident set
size is read from the rusage of its own wait4() — the largest of the process and the children it
waited for (the isolated mesh import), as `/usr/bin/time -v` reports it. Printed per case: the
exit code, the peak RSS in MB, the wall time and the first line of standard error. --size sets
a case's N (rows, keys, frames, bodies: make_memory_cases.py says which); --env sets a variable
for every command (a raised limit, e.g. DQANIM_LIMIT_EXPORT_KEYS=1e9, to measure what a limit
guards). The figures in docs/robustness.md ("Resource policy") are this script's output.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MAKE = os.path.join(ROOT, "tests", "bad_inputs", "make_memory_cases.py")

# Case: (kind, default N for this script, the commands run in the case's folder). N is smaller
# than the sizes where rendering would take minutes; the bytes per unit are what count.
CASES = {
    "gltf_buffer_2_5_gb": ("gltf_buffer_2_5_gb", 0, [["poses", "scene.json", "--frames", "0"]]),
    "node_mesh_buffer_2_5_gb": ("node_mesh_buffer_2_5_gb", 0,
                                [["export", "scene.json", "-o", "out.glb", "-q"]]),
    "gltf_buffer_directory": ("gltf_buffer_directory", 0,
                              [["poses", "scene.json", "--frames", "0"]]),
    "node_mesh_buffer_directory": ("node_mesh_buffer_directory", 0,
                                   [["export", "scene.json", "-o", "out.glb", "-q"]]),
    "node_mesh_glb_400_mb": ("node_mesh_glb_400_mb", 0,
                             [["export", "scene.json", "-o", "out.glb", "-q"]]),
    "data_uri_300_mb": ("data_uri_300_mb", 0, [["poses", "scene.json", "--frames", "0"]]),
    "resample_spline_keys": ("resample_spline_keys", 0,
                             [["poses", "scene.json", "--frames", "0"]]),
    "tum_shared_by_10_bodies": ("tum_shared_by_10_bodies", 0,
                                [["poses", "scene.json", "--frames", "0"]]),
    "gltf_shared_by_10_bodies": ("gltf_shared_by_10_bodies", 0,
                                 [["poses", "scene.json", "--frames", "0"]]),
    "golden_long_entry": ("golden_long_entry", 200,
                          [["golden", "update", "golden.json", "-j", "1"],
                           ["golden", "check", "golden.json", "-j", "1"]]),
    "export_frames_x_bodies": ("export_frames_x_bodies", 0,
                               [["export", "scene.json", "-o", "out.glb", "-q"]]),
    "strobe_10000_bodies": ("strobe_10000_bodies", 0,
                            [["strobe", "scene.json", "-n", "100", "-o", "s.png", "-q"]]),
}


def peak_rss(command, cwd, env):
    """(exit code, peak RSS in bytes, seconds, first stderr line) of one process."""
    start = time.monotonic()
    with tempfile.TemporaryFile() as err:
        process = subprocess.Popen(command, cwd=cwd, env=env, stdout=subprocess.DEVNULL,
                                   stderr=err)
        _, status, usage = os.wait4(process.pid, 0)
        process.returncode = os.waitstatus_to_exitcode(status)
        seconds = time.monotonic() - start
        err.seek(0)
        lines = err.read().decode(errors="replace").splitlines()
    return process.returncode, usage.ru_maxrss * 1024, seconds, (lines[0] if lines else "")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", default=os.path.join(ROOT, "build", "default", "tools",
                                                         "dqanim"))
    parser.add_argument("--only", nargs="*", default=list(CASES))
    parser.add_argument("--size", nargs="*", default=[], help="CASE=N")
    parser.add_argument("--env", nargs="*", default=[], help="NAME=VALUE")
    args = parser.parse_args()
    sizes = dict(item.split("=", 1) for item in args.size)
    env = dict(os.environ)
    env.update(dict(item.split("=", 1) for item in args.env))
    binary = os.path.abspath(args.binary)
    print("%-28s %4s %10s %8s  %s" % ("case", "exit", "peak MB", "seconds", "stderr"))
    for name in args.only:
        kind, n, commands = CASES[name]
        folder = tempfile.mkdtemp(prefix="dqanim-memory-")
        try:
            # In a process of its own: a child's ru_maxrss starts from its parent's at the fork
            # (Linux keeps the high-water mark across exec), so this script must stay small.
            subprocess.run([sys.executable, MAKE, kind, folder, str(sizes.get(name, n))],
                           check=True)
            for command in commands:
                code, rss, seconds, first = peak_rss([binary] + command, folder, env)
                label = name if len(commands) == 1 else name + " " + command[1]
                print("%-28s %4d %10.1f %8.2f  %s" % (label, code, rss / 1e6, seconds,
                                                      first[:150]), flush=True)
        finally:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
