#!/usr/bin/env python3
"""tools/slurm/render-array.sh on a real Slurm cluster: one node on loopback (slurm_cluster.py).

usage: slurm_array_test.py DQANIM RENDER_ARRAY_SCRIPT SCENE

1. The array of 4 shards and its verify job (afterok) finish; the folder verifies and its frames
   and manifest are byte-identical to a single-process `dqanim render`.
2. A second render of 2 shards: task 1 is cancelled (scancel) mid-way, after it wrote a frame;
   the verify job is then cancelled (its dependency can never be met), `dqanim verify` names the
   missing frames of task 1's range; `render-array.sh --resume` submits the array again, which
   keeps every good frame (same inode and time) and renders the rest: the folder verifies and is
   byte-identical to the single-process render. A third `--resume` submits nothing.

Exit 0 passed, 1 failed, 77 skipped (the reason printed: Slurm not installed, the daemons cannot
start). The daemons are stopped at the end, also on failure.
"""

import os
import pathlib
import re
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from slurm_cluster import CannotStart, SlurmCluster  # noqa: E402

SIZE = "160x120"


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def frame_files(directory):
    return sorted(p.name for p in pathlib.Path(directory).glob("frame_*.png"))


def assert_same_render(actual, expected):
    """The frames and the manifest of `actual` are those of `expected`, byte for byte."""
    names = frame_files(expected)
    check(names and frame_files(actual) == names,
          f"{actual} holds {len(frame_files(actual))} frames, the single process {len(names)}")
    differ = [n for n in names
              if (actual / n).read_bytes() != (expected / n).read_bytes()]
    check(not differ, f"frames differ from the single-process render: {differ}")
    check((actual / ".dqanim-render").read_bytes() == (expected / ".dqanim-render").read_bytes(),
          "the render manifests differ")


class Test:
    def __init__(self, cluster, dqanim, script, scene, tmp):
        self.cluster, self.dqanim, self.script, self.scene, self.tmp = (
            cluster, dqanim, script, scene, tmp)
        self.logs = tmp / "logs"

    def dqanim_run(self, *args):
        return subprocess.run([self.dqanim, *map(str, args)], capture_output=True, text=True)

    def submit(self, directory, shards, *extra):
        """render-array.sh: the array job's and the verify job's ids ("" when none)."""
        result = self.cluster.run(
            self.script, "--parsable", "--shards", shards, "--size", SIZE, "--dqanim",
            self.dqanim, "--logs", self.logs, "--sbatch=--cpus-per-task=1", *extra, self.scene,
            directory, cwd=self.tmp)
        out = result.stdout.strip()
        if not out:
            return "", ""
        check(re.fullmatch(r"\d+;\d+", out), f"render-array.sh --parsable printed {out!r}")
        return tuple(out.split(";"))

    def verify(self, directory):
        return self.dqanim_run("verify", directory, self.scene, "--size", SIZE)

    def reference(self):
        ref = self.tmp / "single"
        result = self.dqanim_run("render", self.scene, "-o", ref, "--size", SIZE, "-j", "1",
                                 "--quiet")
        check(result.returncode == 0, f"the single-process render failed: {result.stderr}")
        return ref

    def states_of(self, array, verify):
        return self.cluster.states(array), self.cluster.states(verify)

    def whole_array(self, ref):
        out = self.tmp / "whole"
        array, verify = self.submit(out, 4)
        self.cluster.wait_for(array, verify)
        tasks, (verify_state,) = self.cluster.states(array), self.cluster.states(verify).values()
        check(sorted(tasks) == [0, 1, 2, 3] and
              all(state == "COMPLETED" for state, _ in tasks.values()),
              f"array tasks: {tasks}")
        check(verify_state[0] == "COMPLETED", f"verify job: {verify_state}")
        verify_log = (self.logs / f"dqanim-render-verify-{verify}.out").read_text()
        check(f"{out}: complete, all 48 frames" in verify_log, f"verify job's log: {verify_log}")
        task_log = (self.logs / f"dqanim-render-{array}_2.out").read_text()
        check("shard 2/4 (SLURM_ARRAY_TASK_ID=2" in task_log and "frames 24:35 of 0:47" in task_log,
              f"task 2's log does not say which shard it took: {task_log}")
        result = self.verify(out)
        check(result.returncode == 0, f"dqanim verify: {result.returncode} {result.stdout}")
        assert_same_render(out, ref)
        print(f"array {array} of 4 shards and verify job {verify}: complete, byte-identical")

    def task_process(self, array, task):
        """The pid of the dqanim process of array task `task`, found by its environment."""
        want = {f"SLURM_ARRAY_JOB_ID={array}".encode(), f"SLURM_ARRAY_TASK_ID={task}".encode()}
        for entry in pathlib.Path("/proc").iterdir():
            if not entry.name.isdigit():
                continue
            try:
                if os.path.basename(os.readlink(entry / "exe")) != "dqanim":
                    continue
                environ = set((entry / "environ").read_bytes().split(b"\0"))
            except OSError:
                continue
            if want <= environ:
                return int(entry.name)
        return None

    def stop_task_mid_way(self, array, task, directory, frames):
        """Freezes task `task` (SIGSTOP) as soon as it wrote a frame of `frames`, so that the
        scancel that follows finds it mid-way however busy the machine is; Slurm's SIGCONT and
        SIGTERM then end it (dqanim finishes the frame in flight)."""
        deadline = time.monotonic() + 120
        pid = None
        while time.monotonic() < deadline:
            pid = pid or self.task_process(array, task)
            written = [n for n in frame_files(directory) if int(n[6:10]) in frames]
            if pid and written:
                os.kill(pid, signal.SIGSTOP)
                return len(frame_files(directory))
            time.sleep(0.005)
        raise AssertionError(f"task {array}_{task} wrote no frame in 120 s")

    def cancelled_task_and_resume(self, ref):
        out = self.tmp / "cancelled"
        array, verify = self.submit(out, 2)
        stopped_at = self.stop_task_mid_way(array, 1, out, range(24, 48))
        self.cluster.run("scancel", f"{array}_1")
        self.cluster.wait_for(array, verify)
        tasks = self.cluster.states(array)
        (verify_state,) = self.cluster.states(verify).values()
        check(tasks[0][0] == "COMPLETED" and tasks[1][0] == "CANCELLED", f"array tasks: {tasks}")
        check(verify_state[0] == "CANCELLED", f"the verify job ran: {verify_state}")
        result = self.verify(out)
        check(result.returncode == 1, f"dqanim verify of the cancelled render exited "
                                      f"{result.returncode}: {result.stdout}")
        missing = re.search(r"missing \((\d+)\): (\S+)", result.stdout)
        check(missing and 0 < int(missing.group(1)) < 24, f"verify's report: {result.stdout}")
        first = int(re.match(r"\d+", missing.group(2)).group())
        check(first >= 24 and "--resume --frames" in result.stdout,
              f"the missing frames are not task 1's (24:47): {result.stdout}")
        print(f"task {array}_1 cancelled with {stopped_at} of 48 frames written; verify job "
              f"{verify} cancelled ({verify_state[1]}); missing {missing.group(2)}")

        kept = {n: (out / n).stat() for n in frame_files(out)}
        array2, verify2 = self.submit(out, 2, "--resume")
        self.cluster.wait_for(array2, verify2)
        tasks = self.cluster.states(array2)
        (verify_state,) = self.cluster.states(verify2).values()
        check(all(state == "COMPLETED" for state, _ in tasks.values()) and
              verify_state[0] == "COMPLETED", f"resubmitted: {tasks}, verify {verify_state}")
        result = self.verify(out)
        check(result.returncode == 0, f"dqanim verify after --resume: {result.stdout}")
        assert_same_render(out, ref)
        renewed = [n for n, st in kept.items()
                   if ((out / n).stat().st_ino, (out / n).stat().st_mtime_ns) !=
                   (st.st_ino, st.st_mtime_ns)]
        check(not renewed, f"--resume rendered good frames again: {renewed}")
        print(f"--resume: array {array2} and verify job {verify2} completed; the {len(kept)} "
              f"good frames kept, the folder byte-identical")

        check(self.submit(out, 2, "--resume") == ("", ""), "a --resume of a whole render "
              "submitted jobs")
        check(not self.cluster.run("squeue", "-h").stdout.strip(), "jobs are queued")


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__.strip().splitlines()[2])
    dqanim, script, scene = (os.path.abspath(a) for a in sys.argv[1:])
    with tempfile.TemporaryDirectory(prefix="dqanim-slurm-", ignore_cleanup_errors=True) as tmp:
        tmp = pathlib.Path(tmp)
        tmp.chmod(0o711)  # munged wants every folder above its socket searchable by all
        cluster = SlurmCluster(tmp / "cluster")
        started = time.monotonic()
        try:
            cluster.start()
        except CannotStart as e:
            cluster.stop()
            print(f"SKIPPED: the Slurm daemons cannot start here: {e}")
            return 77
        try:
            test = Test(cluster, dqanim, script, scene, tmp)
            ref = test.reference()
            test.whole_array(ref)
            test.cancelled_task_and_resume(ref)
        except AssertionError as e:
            print(f"FAILED: {e}\n{cluster.logs()}")
            return 1
        finally:
            cluster.stop()
        print(f"passed in {time.monotonic() - started:.1f} s")
        return 0


def interrupted(signum, frame):
    """ctest's timeout, Ctrl-C: the `finally` that stops the daemons runs, undisturbed by more."""
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    print(f"FAILED: interrupted by signal {signum}; stopping the cluster")
    sys.exit(1)


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, interrupted)
    signal.signal(signal.SIGINT, interrupted)
    sys.exit(main())
