"""Serve this experiment folder and save the answers it posts.

    python3 server.py [port] [--host ADDRESS] [--data FOLDER]
    # then open http://127.0.0.1:<port>/index.html?paradigm=single&subject=0

Only what the experiment needs is served: ``index.html``, ``experiment.js``, ``jspsych/*``,
``config.json``, ``stimuli/*.mp4`` and ``trials/*.json`` (GET and HEAD), and only files that really lie in this
folder (a symbolic link out of it is 404); everything else is 404, and there are no directory
listings. ``POST /save?paradigm=<single|fast|double|lipreading>&subject=<n>`` (n: 1 to 12 digits)
takes the jsPsych CSV of the answers (at most 1 MB, a Content-Length required and every byte of it
received; the columns ``paradigm, subject, task, response`` filled on every row, with that
paradigm and subject, and ``trial, stimuli`` on every practice and test answer) and writes ``<paradigm>_<n>.csv`` in the answers folder atomically
(an existing file is kept and the new one numbered); anything else is 400 and writes nothing.

The answers folder (``--data``) is by default ``answers/`` beside the export folder this
experiment folder lies in (``results/<corpus>/turing/answers`` for the pipeline's export):
outside every output of the workflow, so that no rerun of the export deletes them.

It listens on 127.0.0.1 (this computer only) unless ``--host`` names another address, e.g.
``--host 0.0.0.0`` for the machines of a lab network (it then says so: anyone who can reach the
port can take part). Only the Python standard library is needed.
"""

import argparse
import csv
import http.server
import io
import os
import re
import sys
import tempfile
import threading
import urllib.parse

HERE = os.path.dirname(os.path.abspath(__file__))
PARADIGMS = {"single", "fast", "double", "lipreading"}
COLUMNS = ("paradigm", "subject", "task", "response")
#: Columns filled on the rows of the tasks that show clips.
TRIAL_COLUMNS = {"practice": ("trial", "stimuli"), "response": ("trial", "stimuli")}
MAX_BODY = 1 << 20
SUBJECT = re.compile(r"[0-9]{1,12}")
#: Where the answers go unless --data says: answers/ beside the export folder (``experiment/..``).
DEFAULT_DATA = os.path.normpath(os.path.join(HERE, os.pardir, os.pardir, "answers"))
SERVED = re.compile(r"/(index\.html|experiment\.js|config\.json|jspsych/[A-Za-z0-9_.-]+|stimuli/[A-Za-z0-9_.-]+\.mp4|"
                    r"trials/[A-Za-z0-9_.-]+\.json)")
_SAVING = threading.Lock()


def check_answers(body: bytes, paradigm: str, subject: str) -> str | None:
    """Why ``body`` is not this subject's answers as the experiment writes them (None if it is)."""
    try:
        rows = list(csv.DictReader(io.StringIO(body.decode("utf-8"))))
    except (UnicodeDecodeError, csv.Error) as err:
        return f"not a CSV file ({err})"
    if not rows:
        return "no answers in the CSV"
    missing = [c for c in COLUMNS if c not in rows[0]]
    if missing:
        return f"the CSV lacks the columns {', '.join(missing)}"
    for i, r in enumerate(rows, 1):
        needed = COLUMNS + TRIAL_COLUMNS.get(r.get("task"), ())
        if None in r or any(r.get(c) in (None, "") for c in needed):
            return f"row {i} of the CSV is incomplete"
    if any(r["paradigm"] != paradigm or r["subject"] != subject for r in rows):
        return f"rows of another paradigm or subject than {paradigm} {subject}"
    return None


def save(body: bytes, paradigm: str, subject: str, data: str = DEFAULT_DATA) -> str:
    """Write the answers to the folder ``data`` (numbered if the subject's file exists) through a
    temporary file renamed into place (removed if anything fails); returns the file's name."""
    os.makedirs(data, exist_ok=True)
    with _SAVING:                                   # one writer at a time: no two saves take one name
        target, n = os.path.join(data, f"{paradigm}_{subject}.csv"), 1
        while os.path.exists(target):
            target, n = os.path.join(data, f"{paradigm}_{subject}_{n}.csv"), n + 1
        fd, tmp = tempfile.mkstemp(dir=data, prefix=".", suffix=".part")
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(body)
                fh.flush()
                os.fsync(fh.fileno())
            os.replace(tmp, target)
        except BaseException:
            os.unlink(tmp)
            raise
    return os.path.basename(target)


def inside(folder: str, path: str) -> bool:
    """Whether ``path``, symbolic links resolved, lies inside ``folder``."""
    root = os.path.realpath(folder)
    return os.path.realpath(path).startswith(root + os.sep)


class Handler(http.server.SimpleHTTPRequestHandler):
    #: The answers folder (set by :func:`serve`).
    data = DEFAULT_DATA
    #: Seconds a client may stay silent mid-request before the connection is dropped.
    timeout = 60

    def send_head(self):
        path = urllib.parse.urlparse(self.path).path
        if path == "/":
            path = "/index.html"
        if not SERVED.fullmatch(path) or not inside(self.directory, self.translate_path(path)):
            self.send_error(404, "not part of the experiment")
            return None
        self.path = path
        return super().send_head()

    def list_directory(self, path):
        self.send_error(404, "no listings")
        return None

    def do_POST(self):
        url = urllib.parse.urlparse(self.path)
        query = urllib.parse.parse_qs(url.query)
        paradigm = query.get("paradigm", [""])[0]
        subject = query.get("subject", [""])[0]
        if url.path != "/save" or paradigm not in PARADIGMS or not SUBJECT.fullmatch(subject):
            self.send_error(400, "POST /save?paradigm=<single|fast|double|lipreading>&subject=<n> (n: 1 to 12 digits)")
            return
        length = self.headers.get("Content-Length")
        if length is None or not re.fullmatch(r"[0-9]+", length.strip()):
            self.send_error(411 if length is None else 400, "a Content-Length (bytes) is required")
            return
        if int(length) > MAX_BODY:
            self.send_error(413, f"answers of more than {MAX_BODY} bytes")
            return
        expected = int(length)
        try:
            body = self.rfile.read(expected)
        except TimeoutError:
            body = b""
        if len(body) != expected:
            self.send_error(400, f"the answers ended after {len(body)} of their {expected} bytes (Content-Length)")
            return
        problem = check_answers(body, paradigm, subject)
        if problem:
            self.send_error(400, problem)
            return
        try:
            name = save(body, paradigm, subject, self.data)
        except OSError as err:                      # a full disk, a folder not writable: nothing is left behind
            self.send_error(500, f"the answers could not be saved ({err.strerror or err})")
            return
        self.send_response(200)
        self.send_header("Content-Type", "text/plain")
        self.end_headers()
        self.wfile.write(f"saved {name}\n".encode())

    def log_message(self, fmt, *args):
        sys.stderr.write("%s\n" % (fmt % args))


class Server(http.server.ThreadingHTTPServer):
    request_queue_size = 128                        # a class of subjects finishing at once is not refused


def serve(host: str = "127.0.0.1", port: int = 8000, data: str = DEFAULT_DATA) -> Server:
    """The server (not yet serving) on ``host``:``port`` (0: any free port), saving answers to ``data``."""
    handler = type("ExperimentHandler", (Handler,), {"data": os.path.abspath(data)})
    return Server((host, port), lambda *a, **k: handler(*a, directory=HERE, **k))


def main(argv=None):
    ap = argparse.ArgumentParser(description="Serve the chapter 10 experiments and save their answers.")
    ap.add_argument("port", nargs="?", type=int, default=8000, help="port (0: any free one); default 8000")
    ap.add_argument("--host", default="127.0.0.1",
                    help="address to listen on; default 127.0.0.1 (this computer only), 0.0.0.0 for a lab network")
    ap.add_argument("--data", default=DEFAULT_DATA,
                    help="folder the answers are saved in; default answers/ beside the export folder (%(default)s)")
    args = ap.parse_args(argv)
    if inside(HERE, args.data) or os.path.realpath(args.data) == os.path.realpath(HERE):
        ap.error(f"--data {args.data}: inside the experiment folder, which is served and which a rerun of the "
                 "export replaces; choose a folder outside it")
    server = serve(args.host, args.port, args.data)
    if args.host not in ("127.0.0.1", "localhost", "::1"):
        print(f"warning: listening on {args.host}: anyone who can reach port {server.server_address[1]} can take "
              "part and post answers", file=sys.stderr, flush=True)
    print(f"serving {HERE} on http://{args.host}:{server.server_address[1]}/; answers are saved in "
          f"{os.path.abspath(args.data)}", flush=True)
    server.serve_forever()


if __name__ == "__main__":
    main()
