"""The native engine: runs of a plan through `odin-sim campaign --run-json` (campaign/src/run_json.rs),
the local runner's own code for one run, so that each row is the local runner's row, text for
text. A call starts one process for a few runs: the process start and the FMU's unpacking are
paid once per call, not per run.

The process is killed by the kernel when the thread that started it dies (PR_SET_PDEATHSIG,
set by the binary), so a Dask worker killed with SIGKILL leaves no run going."""
import json
import subprocess

from .results import row as python_row


def decode(value):
    """A metric of an answer line: a JSON number, or "NaN" / "inf" / "-inf" (JSON has no NaN)."""
    if isinstance(value, str):
        if value not in ("NaN", "inf", "-inf"):
            raise ValueError(f"{value!r} is not a metric value (a number, \"NaN\", \"inf\" or \"-inf\")")
        return float(value)
    return float(value)


def command(binary, controller, metrics):
    """`binary` is the odin-sim executable; its `campaign --run-json` mode answers the runs."""
    return [str(binary), "campaign", "--run-json", "--fmu", str(controller), "--metrics", ",".join(metrics)]


class Answer:
    """One run's answer: `row` (its results.csv cells), `ok`, `metrics` (name -> float, None for a
    failed run), `error`, `wall` (s)."""

    def __init__(self, run_id, row, ok, metrics=None, error=None, wall=0.0):
        self.id, self.row, self.ok, self.metrics, self.error, self.wall = run_id, row, ok, metrics, error, wall


def _parse(line, run, metrics):
    a = json.loads(line)
    if a.get("id") != run["id"]:
        raise ValueError(f"odin-sim campaign --run-json answered {a.get('id')!r} where run {run['id']} was expected")
    values = None if a["metrics"] is None else {m: decode(a["metrics"][m]) for m in metrics}
    return Answer(a["id"], a["row"], bool(a["ok"]), values, a["error"], float(a["wall_time_s"]))


def _failed(run, metrics, message):
    # A run the process could not answer: a failed row in the runners' format, as a failed run's.
    return Answer(run["id"], python_row(run, metrics, None, 0.0, error=message), False, error=message)


def task(runs, metrics, controller, binary):
    """The Dask runner's native task: a few runs in one `odin-sim campaign --run-json` process;
    returns a list of (id, row, ok), the rows exactly as the local runner writes them."""
    return [(a.id, a.row, a.ok) for a in run(runs, metrics, controller, binary)]


def run(runs, metrics, controller, binary):
    """Runs `runs` (objects of a plan's "runs") with the metrics `metrics`; returns one Answer per
    run, in order. A run the binary reports as failed is a failed Answer. When the process dies
    in the middle (a signal: an FMU that crashed), the run it was on is a failed Answer naming
    how it ended and the runs after it are given to a new process; when it ends with an error
    before answering any run (the FMU cannot be loaded, a refused input), every run left is a
    failed Answer with its message."""
    answers, todo = [], list(runs)
    while todo:
        text = "".join(json.dumps(r) + "\n" for r in todo)
        try:
            p = subprocess.run(command(binary, controller, metrics), input=text, capture_output=True, text=True)
            out, err, rc = p.stdout, p.stderr, p.returncode
        except OSError as e:
            out, err, rc = "", f"cannot start {binary}: {e}", None
        got = []
        for line, r in zip(out.splitlines(), todo):
            try:
                got.append(_parse(line, r, metrics))
            except (ValueError, KeyError, TypeError) as e:
                # A torn or foreign line: the process did not finish this run properly.
                err = f"{err} (bad answer line: {e})"
                break
        answers += got
        todo = todo[len(got):]
        if not todo:
            break
        how = (f"ended by signal {-rc}" if rc is not None and rc < 0 else
               "could not be started" if rc is None else f"exited with status {rc}")
        message = f"odin-sim campaign --run-json {how} on this run: {' '.join(err.split())[-2000:] or 'no message'}"
        if got or (rc is not None and rc < 0):
            answers.append(_failed(todo[0], metrics, message))
            todo = todo[1:]
        else:
            answers += [_failed(r, metrics, message) for r in todo]
            todo = []
    return answers
