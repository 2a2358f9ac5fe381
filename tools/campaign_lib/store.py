"""Campaign results on disk, under the campaign's output folder OUT:

    OUT/results/SHARD.jsonl   one JSON line per finished job, appended by one writer per shard
    OUT/jobs/ID/              the job's files (plan.json, verdict.json, grasp.png, last_frame.png)
    OUT/results.jsonl         the merged results (`tools/campaign merge`), latest line per job

A line is appended with one write() of the complete line on an O_APPEND descriptor, after the
job's folder is in place (renamed from a temporary one). A job killed before that leaves no
line and is run again; a reader skips a line that is cut short (a full disk) and says so.
"""
import json
import os
import socket
import tempfile


def results_dir(out):
    return os.path.join(out, "results")


def append_record(out, shard, record):
    os.makedirs(results_dir(out), exist_ok=True)
    line = (json.dumps(record, sort_keys=True) + "\n").encode()
    fd = os.open(os.path.join(results_dir(out), shard + ".jsonl"), os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        n = os.write(fd, line)
        if n != len(line):
            raise OSError(f"short write to shard {shard} ({n} of {len(line)} bytes)")
    finally:
        os.close(fd)


def read_lines(path):
    """(records, bad) of one JSONL file: complete, parseable lines with an id, and the count of others."""
    records, bad = [], 0
    with open(path, "rb") as f:
        lines = f.read().split(b"\n")
    if lines.pop().strip():
        bad += 1  # the last line has no newline: cut short
    for raw in lines:
        if not raw.strip():
            continue
        try:
            r = json.loads(raw)
            if not isinstance(r, dict) or "id" not in r:
                raise ValueError
            records.append(r)
        except ValueError:
            bad += 1
    return records, bad


def shard_files(out):
    d = results_dir(out)
    if not os.path.isdir(d):
        return []
    return sorted(os.path.join(d, f) for f in os.listdir(d) if f.endswith(".jsonl"))


def latest(out):
    """(records by id, latest finished first wins, bad line count) over all shards."""
    by_id, bad = {}, 0
    for path in shard_files(out):
        recs, b = read_lines(path)
        bad += b
        for r in recs:
            old = by_id.get(r["id"])
            if old is None or r.get("finished_at", 0) >= old.get("finished_at", 0):
                by_id[r["id"]] = r
    return by_id, bad


def write_atomic(path, text):
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=d, prefix="." + os.path.basename(path) + ".")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def merge(out, order=None):
    """Writes OUT/results.jsonl: one line per job (its latest record), in `order` (job ids)
    when given, else sorted by id. Returns (records written, bad lines skipped)."""
    by_id, bad = latest(out)
    ids = [i for i in order if i in by_id] if order else sorted(by_id)
    write_atomic(os.path.join(out, "results.jsonl"), "".join(json.dumps(by_id[i], sort_keys=True) + "\n" for i in ids))
    return len(ids), bad


def default_shard(prefix):
    return f"{prefix}-{socket.gethostname()}-{os.getpid()}"
