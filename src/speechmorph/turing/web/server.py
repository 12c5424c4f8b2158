"""Serve this experiment folder on 127.0.0.1 and save the answers it posts.

    python3 server.py [port]        # then open http://127.0.0.1:<port>/index.html?paradigm=single&subject=0

POST /save?paradigm=<single|fast|double>&subject=<n> with a CSV body writes
data/<paradigm>_<n>.csv (atomically; an existing file is kept and the new one numbered).
Only the Python standard library is needed.
"""

import http.server
import os
import re
import sys
import tempfile
import urllib.parse
from functools import partial

HERE = os.path.dirname(os.path.abspath(__file__))
PARADIGMS = {"single", "fast", "double"}


class Handler(http.server.SimpleHTTPRequestHandler):
    def do_POST(self):
        url = urllib.parse.urlparse(self.path)
        query = urllib.parse.parse_qs(url.query)
        paradigm = query.get("paradigm", [""])[0]
        subject = query.get("subject", [""])[0]
        if url.path != "/save" or paradigm not in PARADIGMS or not re.fullmatch(r"[0-9]+", subject):
            self.send_error(400, "POST /save?paradigm=<single|fast|double>&subject=<n>")
            return
        body = self.rfile.read(int(self.headers.get("Content-Length", 0)))
        data = os.path.join(HERE, "data")
        os.makedirs(data, exist_ok=True)
        target = os.path.join(data, f"{paradigm}_{subject}.csv")
        n = 1
        while os.path.exists(target):
            target = os.path.join(data, f"{paradigm}_{subject}_{n}.csv")
            n += 1
        fd, tmp = tempfile.mkstemp(dir=data, suffix=".part")
        with os.fdopen(fd, "wb") as fh:
            fh.write(body)
        os.replace(tmp, target)
        self.send_response(200)
        self.end_headers()
        self.wfile.write(b"saved\n")

    def log_message(self, fmt, *args):
        sys.stderr.write("%s\n" % (fmt % args))


def main():
    port = int(sys.argv[1]) if len(sys.argv) > 1 else 8000
    server = http.server.ThreadingHTTPServer(("127.0.0.1", port), partial(Handler, directory=HERE))
    print(f"serving {HERE} on http://127.0.0.1:{server.server_address[1]}/", flush=True)
    server.serve_forever()


if __name__ == "__main__":
    main()
