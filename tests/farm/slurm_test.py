#!/usr/bin/env python3
"""A real single-node Slurm cluster renders a sequence as a job array (docs/farm.md).

Starts munged, slurmctld and slurmd from a configuration written into a temporary folder (as root;
free ports; its own munge key), then:
  1. renders a 48-frame sequence single-machine with lsrender, and the same sequence as an 8-task
     array through scripts/slurm/lsrender-array.sbatch: every frame byte-identical;
  2. renders it again as an array, kills task 3 after two of its six frames (SIGKILL to its processes), resubmits that
     task alone: it renders exactly the missing frames, leaves the others untouched, and the
     sequence is again byte-identical;
  3. scripts/slurm/collect.sh reports missing frames and accepts the complete sequence.
Every daemon and job step is stopped at the end, also on failure and on SIGTERM or SIGINT; if the
test dies without stopping them (SIGKILL), the kernel kills the daemons with it, and the job steps,
which slurmd detaches, are the test's children (it is a subreaper), so that a time limit ending the
test's process tree ends them too. Exits 77 (skipped) with a message where the daemons cannot be
started (not root, Slurm or munge missing, or they do not come up).
"""
import argparse
import ctypes
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

SKIP = 77
FRAMES = 48
TASKS = 8
KILLED_TASK = 3


def skip(message):
    print(f"SKIPPED: {message}")
    sys.exit(SKIP)


LIBC = ctypes.CDLL(None, use_errno=True)
PR_SET_PDEATHSIG = 1
PR_SET_CHILD_SUBREAPER = 36


def die_with_parent():
    """In a child before exec: the kernel kills it when this test's process ends, however it ends."""
    LIBC.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


def children():
    """This process's children, zombies included. The test is a subreaper, so the job steps slurmd
    detaches (slurmstepd and what it runs) are among them once slurmd is gone, and a time limit that
    ends this process's tree ends them too."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        state, parent = stat[stat.rfind(")") + 2:].split()[:2]
        if int(parent) == os.getpid():
            found.append((int(entry), state))
    return found


def stop_on_signal(signum, _frame):
    # An exception, so that the `finally` that stops the daemons runs.
    raise SystemExit(128 + signum)


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("", 0))
        return s.getsockname()[1]


# The program: an aperture pull, a thin lens whose width follows LiTime(), 256 lens samples a
# pixel over a procedural scene seen through it. Heavy enough per frame that a task can be
# killed between frames; every frame differs.
SHADER = """
LtColor shade(LtRay r)
{
  LtFloat t = (-1.0 - r.pos.z) / r.dir.z;
  LtVec3 h = r.pos + t * r.dir;
  return LtVec4(0.5 + 0.5 * sin(h.x * 9.0), 0.5 + 0.5 * cos(h.y * 7.0), 0.5 + 0.5 * sin((h.x - h.y) * 5.0), 1);
}

LtColor main(LtVec2 currentPixel)
{
  LtColor col = LtVec4(0, 0, 0, 0);
  LtFloat aperture = 0.5 + 0.5 * sin(LiTime() * 3.0);
  for (LtFloat i = 0; i < 16; i += 1) {
    for (LtFloat j = 0; j < 16; j += 1) {
      LtVec2 lens = (LtVec2(i, j) / 15.0 * 2.0 - 1.0) * aperture;
      col += shade(LiGetRay(0, currentPixel, lens));
    }
  }
  // A slow fade as well, so that frames differ even where the aperture turns.
  return col / 256.0 * LtVec4(1, 1, 0.8, 1) + LtVec4(0, 0, LiTime() * 0.1, 0);
}
"""

# The scene beside this file: one thin-lens camera.
SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scene.toml")


class Cluster:
    """munged, slurmctld and slurmd on this machine, configured in `root`."""

    def __init__(self, root):
        self.root = root
        self.processes = []
        self.env = dict(os.environ, SLURM_CONF=os.path.join(root, "slurm.conf"))

    def path(self, *parts):
        return os.path.join(self.root, *parts)

    def start(self):
        for d in ("state", "spool", "log", "munge-key", "munge-run"):
            os.makedirs(self.path(d), exist_ok=True)
        os.chmod(self.path("munge-key"), 0o700)
        os.chmod(self.path("munge-run"), 0o755)
        key = self.path("munge-key", "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        socket_path = self.path("munge-run", "munge.socket")
        self.spawn("munged", ["munged", "--foreground", "--force", f"--key-file={key}", f"--socket={socket_path}",
                              f"--log-file={self.path('log', 'munged.log')}",
                              f"--pid-file={self.path('munge-run', 'munged.pid')}",
                              f"--seed-file={self.path('munge-key', 'munged.seed')}"])
        if not self.wait(lambda: os.path.exists(socket_path), 15):
            return self.failed("munged did not create its socket")
        # Addresses given, so that nothing depends on the machine's name resolving.
        host = socket.gethostname().split(".")[0]
        cpus = os.cpu_count() or 1
        with open(self.path("slurm.conf"), "w") as f:
            f.write(f"""ClusterName=lightshop
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
AuthType=auth/munge
AuthInfo=socket={socket_path}
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation={self.path('state')}
SlurmdSpoolDir={self.path('spool')}
SlurmctldPidFile={self.path('slurmctld.pid')}
SlurmdPidFile={self.path('slurmd.pid')}
SlurmctldLogFile={self.path('log', 'slurmctld.log')}
SlurmdLogFile={self.path('log', 'slurmd.log')}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
KillWait=2
NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN
PartitionName=main Nodes={host} Default=YES MaxTime=INFINITE State=UP OverSubscribe=FORCE:{TASKS}
""")
        conf = self.path("slurm.conf")
        self.spawn("slurmctld", ["slurmctld", "-D", "-i", "-f", conf])
        self.spawn("slurmd", ["slurmd", "-D", "-f", conf])
        def idle():
            r = subprocess.run(["sinfo", "-h", "-o", "%T"], env=self.env, capture_output=True, text=True)
            return r.returncode == 0 and r.stdout.strip() in ("idle", "mixed")
        if not self.wait(idle, 40):
            return self.failed("the node did not become idle")
        return True

    def spawn(self, name, argv):
        log = open(self.path("log", name + ".out"), "w")
        p = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, env=self.env, start_new_session=True,
                             preexec_fn=die_with_parent)
        log.close()
        self.processes.append((name, p))

    def wait(self, condition, seconds):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            if condition():
                return True
            if any(p.poll() is not None for _, p in self.processes):
                return False
            time.sleep(0.1)
        return False

    def failed(self, why):
        self.why = why
        return False

    def logs(self):
        out = []
        logs = [self.path("log", n) for n in sorted(os.listdir(self.path("log")))]
        work = self.path("work")
        if os.path.isdir(work):
            logs += [os.path.join(work, n) for n in sorted(os.listdir(work)) if n.endswith(".log")]
        for name in logs:
            with open(name, errors="replace") as f:
                tail = f.read()[-2000:]
            out.append(f"--- {os.path.basename(name)}\n{tail}")
        return "\n".join(out)

    def stop(self):
        # Jobs first, then the daemons, newest first, each by its own process id.
        subprocess.run(["scancel", "--full", "--user=root"], env=self.env, capture_output=True, timeout=10)
        for name, p in reversed(self.processes):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        self.processes.clear()
        # Job steps the cancelled jobs left behind, now this process's own.
        for pid, state in children():
            try:
                if state != "Z":
                    os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
            except (ProcessLookupError, ChildProcessError):
                pass

    def sbatch(self, args, cwd, env):
        # The tasks get the submitter's environment (sbatch --export=ALL): LSRENDER among it.
        r = subprocess.run(["sbatch", "--parsable"] + args, env=dict(env, SLURM_CONF=self.env["SLURM_CONF"]),
                           capture_output=True, text=True, cwd=cwd)
        if r.returncode != 0:
            raise AssertionError(f"sbatch failed: {r.stderr}")
        return r.stdout.strip().split(";")[0]

    def wait_for_job(self, job, seconds):
        def gone():
            r = subprocess.run(["squeue", "-h", "-j", job, "-o", "%i"], env=self.env, capture_output=True, text=True)
            return r.returncode == 0 and r.stdout.strip() == ""
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            if gone():
                return
            time.sleep(0.2)
        raise AssertionError(f"job {job} still running after {seconds} s\n{self.logs()}")


def is_task_process(pid, task):
    """Whether process `pid` is the renderer of array task `task`: an lsrender whose environment
    says it belongs to that task. A listed id can belong to another task's step by the time it is
    checked (the tasks share this one node), and killing that one would lose a frame the test
    expects to find."""
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            argv = [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
        with open(f"/proc/{pid}/environ", "rb") as f:
            environment = f.read().split(b"\0")
    except OSError:
        return False
    return (bool(argv) and os.path.basename(argv[0]) == "lsrender"
            and f"SLURM_ARRAY_TASK_ID={task}".encode() in environment)


def frame_name(frame):
    return f"{frame:04d}.png"


def read(path):
    with open(path, "rb") as f:
        return f.read()


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lsrender", required=True)
    parser.add_argument("--scripts", required=True, help="the scripts/slurm folder")
    args = parser.parse_args()
    lsrender = os.path.abspath(args.lsrender)
    array_script = os.path.join(os.path.abspath(args.scripts), "lsrender-array.sbatch")
    collect = os.path.join(os.path.abspath(args.scripts), "collect.sh")

    if os.geteuid() != 0:
        skip("the Slurm test starts munged, slurmctld and slurmd and needs root")
    missing = [b for b in ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scancel", "scontrol")
               if shutil.which(b) is None]
    if missing:
        skip(f"not installed: {', '.join(missing)} (Debian: slurm-wlm munge, scripts/install-deps.sh)")

    signal.signal(signal.SIGTERM, stop_on_signal)
    signal.signal(signal.SIGINT, stop_on_signal)
    LIBC.prctl(PR_SET_CHILD_SUBREAPER, 1)
    root = tempfile.mkdtemp(prefix="lightshop-slurm-")
    os.chmod(root, 0o755)
    cluster = Cluster(root)
    try:
        if not cluster.start():
            logs = cluster.logs()
            cluster.stop()
            skip(f"the Slurm daemons cannot start here: {cluster.why}\n{logs}")
        work = os.path.join(root, "work")
        os.makedirs(work)
        shutil.copyfile(SCENE, os.path.join(work, "scene.toml"))
        with open(os.path.join(work, "aperture.lsl"), "w") as f:
            f.write(SHADER)
        # 96x96: at 64x64 a task could render all six of its frames before the kill landed.
        common = ["--size", "96x96", "--fps", "24"]
        env = dict(os.environ, MESA_SHADER_CACHE_DISABLE="true", LSRENDER=lsrender)

        # 1. One machine.
        t0 = time.monotonic()
        r = subprocess.run([lsrender, "scene.toml", "aperture.lsl", "--frames", f"0-{FRAMES - 1}", "-q",
                            "-o", "single/%04d.png"] + common, cwd=work, env=env, capture_output=True, text=True)
        check(r.returncode == 0, f"single-machine render failed: {r.stdout}{r.stderr}")
        print(f"single machine: {FRAMES} frames in {time.monotonic() - t0:.1f} s")
        reference = {f: read(os.path.join(work, "single", frame_name(f))) for f in range(FRAMES)}
        check(len(set(reference.values())) == FRAMES, "every frame of the aperture pull should differ")

        # The array, as a user submits it (the script's #SBATCH lines give the 8 tasks).
        t0 = time.monotonic()
        job = cluster.sbatch(["--output=" + os.path.join(work, "array-%a.log"), array_script, "scene.toml",
                              "aperture.lsl", f"0-{FRAMES - 1}", "array/%04d.png"] + common, work, env)
        cluster.wait_for_job(job, 120)
        print(f"array of {TASKS} tasks: {FRAMES} frames in {time.monotonic() - t0:.1f} s")
        for f in range(FRAMES):
            p = os.path.join(work, "array", frame_name(f))
            check(os.path.exists(p), f"frame {f} missing after the array\n{cluster.logs()}")
            check(read(p) == reference[f], f"frame {f} differs from the single-machine render")
        check(sorted(os.listdir(os.path.join(work, "array"))) == [frame_name(f) for f in range(FRAMES)],
              "the array left files besides the frames")
        for task in range(TASKS):
            with open(os.path.join(work, f"array-{task}.log")) as f:
                log = f.read()
            check(f"shard {task}/{TASKS}: 6 of frames 0-47" in log, f"task {task} did not render its shard:\n{log}")

        # 2. Kill task 3 after two of its frames, resubmit it.
        killed_frames = list(range(KILLED_TASK, FRAMES, TASKS))
        out = os.path.join(work, "killed")
        job = cluster.sbatch(["--output=" + os.path.join(work, "killed-%a.log"), array_script, "scene.toml",
                              "aperture.lsl", f"0-{FRAMES - 1}", "killed/%04d.png"] + common, work, env)
        def done_of_task():
            return [f for f in killed_frames if os.path.exists(os.path.join(out, frame_name(f)))]
        # Once two of its six frames are on disk, SIGKILL the task's processes (as an
        # out-of-memory kill or a lost node would), straight from their ids on this node, so that the
        # kill lands between frames rather than a scheduler round-trip later.
        deadline = time.monotonic() + 120
        pids = []
        task_job = ""
        while time.monotonic() < deadline:
            if not pids:
                r = subprocess.run(["squeue", "-h", "-j", f"{job}_{KILLED_TASK}", "-t", "R", "-o", "%A"], env=cluster.env,
                                   capture_output=True, text=True)
                task_job = r.stdout.strip()
                if task_job:
                    r = subprocess.run(["scontrol", "listpids", task_job], env=cluster.env, capture_output=True, text=True)
                    pids = [int(w[0]) for w in (line.split() for line in r.stdout.splitlines()) if w and w[0].isdigit()]
            if pids and len(done_of_task()) >= 2:
                break
            time.sleep(0.01)
        if task_job:  # the ids again, now that the task renders: its lsrender may have started since
            r = subprocess.run(["scontrol", "listpids", task_job], env=cluster.env, capture_output=True, text=True)
            pids += [int(w[0]) for w in (line.split() for line in r.stdout.splitlines()) if w and w[0].isdigit()]
        seen = done_of_task()
        check(pids and len(seen) >= 2, f"task {KILLED_TASK} never got going (pids {pids}, frames {seen})\n{cluster.logs()}")
        for pid in pids:
            # Only the task's renderer, checked just before the kill: a listed id may belong to a
            # step helper, or have ended and been reused by a process of another test beside this one.
            if pid <= 1 or pid == os.getpid() or not is_task_process(pid, KILLED_TASK):
                continue
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        cluster.wait_for_job(job, 120)
        present = done_of_task()
        lost = [f for f in killed_frames if f not in present]
        print(f"task {KILLED_TASK} killed after frames {present}; missing {lost}")
        check(lost, "the task finished before it could be killed: frames render too fast for this test")
        for f in range(FRAMES):
            if f not in killed_frames:
                check(read(os.path.join(out, frame_name(f))) == reference[f], f"frame {f} of the other tasks differs")
        # The collect script sees the hole.
        r = subprocess.run([collect, os.path.join(out, "%04d.png"), f"0-{FRAMES - 1}"], capture_output=True, text=True)
        check(r.returncode == 1 and f"{len(lost)} of {FRAMES} frames missing: {' '.join(map(str, lost))}" in r.stderr,
              f"collect.sh should list the missing frames: {r.returncode} {r.stdout}{r.stderr}")
        before = {f: os.stat(os.path.join(out, frame_name(f))) for f in range(FRAMES) if f not in lost}

        # Resubmitted alone, the task is an array of one: it takes the whole range and renders
        # exactly what is not on disk.
        job = cluster.sbatch([f"--array={KILLED_TASK}", "--output=" + os.path.join(work, "resubmitted.log"), array_script,
                              "scene.toml", "aperture.lsl", f"0-{FRAMES - 1}", "killed/%04d.png"] + common, work, env)
        cluster.wait_for_job(job, 120)
        with open(os.path.join(work, "resubmitted.log")) as f:
            log = f.read()
        check(f"rendered {len(lost)} frame" in log and f"{FRAMES - len(lost)} frames already on disk" in log,
              f"the resubmitted task should render only the {len(lost)} missing frames:\n{log}")
        for f in lost:
            check(f"lsrender: frame {f} " in log, f"frame {f} was not rendered by the resubmitted task:\n{log}")
        for f, st in before.items():
            now = os.stat(os.path.join(out, frame_name(f)))
            check((now.st_ino, now.st_mtime_ns) == (st.st_ino, st.st_mtime_ns), f"frame {f} was rewritten")
        for f in range(FRAMES):
            check(read(os.path.join(out, frame_name(f))) == reference[f], f"frame {f} differs after the resubmission")

        # 3. Complete: collect accepts it (and makes a movie where ffmpeg is installed).
        movie = os.path.join(work, "killed.mp4")
        r = subprocess.run([collect, os.path.join(out, "%04d.png"), f"0-{FRAMES - 1}", "-o", movie],
                           capture_output=True, text=True)
        check(r.returncode == 0 and f"all {FRAMES} frames present" in r.stdout, f"collect.sh: {r.stdout}{r.stderr}")
        if shutil.which("ffmpeg"):
            check(os.path.getsize(movie) > 0, "ffmpeg made no movie")
        else:
            check("ffmpeg is not installed" in r.stderr and not os.path.exists(movie), r.stderr)
        print("OK")
    except AssertionError as e:
        print(f"FAILED: {e}")
        return 1
    finally:
        cluster.stop()
        shutil.rmtree(root, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
