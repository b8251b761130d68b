"""results.jsonl of a batch: one JSON object a line, one line a mesh.

Only the driver writes it. Each line goes out as one write() of the whole
line, newline included, then fsync, so a batch killed at any moment leaves
complete lines followed by at most one torn line without its newline; the next
run cuts that torn tail off before it appends.
"""

import json
import os


class ResultsFile:
    def __init__(self, path):
        self.path = path
        self._fd = None

    def load(self, redo=lambda record: False):
        """Reads the finished records, by mesh, and leaves the file ready to append.

        A torn last line is truncated away. Lines for which redo(record) holds
        (--retry-failed), lines that do not parse and all but the last line of
        a mesh are dropped by rewriting the file (atomically, by a rename);
        when there is nothing to drop the file is not touched at all.
        """
        try:
            with open(self.path, "rb") as f:
                data = f.read()
        except FileNotFoundError:
            return {}
        complete = data.rfind(b"\n") + 1  # bytes up to the last newline
        records, dropped = {}, 0
        for line in data[:complete].splitlines():
            try:
                record = json.loads(line)
                mesh = record["mesh"]
            except (ValueError, TypeError, KeyError):
                dropped += 1
                continue
            if mesh in records:
                dropped += 1
            records[mesh] = record
        kept = {mesh: record for mesh, record in records.items() if not redo(record)}
        dropped += len(records) - len(kept)
        if dropped:
            self._rewrite(kept.values())
        elif complete < len(data):
            os.truncate(self.path, complete)
        return kept

    def append(self, record):
        if self._fd is None:
            self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        line = (json.dumps(record, sort_keys=False) + "\n").encode("utf-8")
        view = memoryview(line)
        while view:  # a regular file takes the line in one write; loop for the rare short write
            view = view[os.write(self._fd, view):]
        os.fsync(self._fd)

    def close(self):
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def _rewrite(self, records):
        temporary = self.path + ".tmp"
        with open(temporary, "wb") as f:
            for record in records:
                f.write((json.dumps(record) + "\n").encode("utf-8"))
            f.flush()
            os.fsync(f.fileno())
        os.replace(temporary, self.path)
        directory = os.open(os.path.dirname(os.path.abspath(self.path)), os.O_RDONLY)
        try:
            os.fsync(directory)  # the rename itself survives a crash
        finally:
            os.close(directory)
