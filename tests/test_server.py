"""The experiment server on the loopback interface: it serves the experiment and nothing else,
and saves only well-formed answers of at most 1 MB, every one of them."""

import http.client
import importlib.util
import shutil
import threading
from concurrent.futures import ThreadPoolExecutor

import pytest

from conftest import REPO

SERVER = REPO / "src" / "speechmorph" / "turing" / "web" / "server.py"


def answers(paradigm="single", subject="3", rows=2, tag="") -> bytes:
    lines = ["paradigm,subject,trial,stimuli,response"]
    lines += [f"{paradigm},{subject},{t},clip_00{t}.mp4{tag},r" for t in range(rows)]
    return ("\n".join(lines) + "\n").encode()


@pytest.fixture
def server(tmp_path):
    """A copy of server.py serving a small experiment folder; yields (folder, port)."""
    folder = tmp_path / "experiment"
    for sub in ("stimuli", "trials", "jspsych", "data"):
        (folder / sub).mkdir(parents=True)
    shutil.copy(SERVER, folder / "server.py")
    (folder / "index.html").write_text("<html></html>")
    (folder / "experiment.js").write_text("// js")
    (folder / "stimuli" / "clip_001.mp4").write_bytes(b"\0" * 100)
    (folder / "trials" / "single_3.json").write_text("[]")
    (folder / "data" / "single_1.csv").write_bytes(answers(subject="1"))
    spec = importlib.util.spec_from_file_location("experiment_server", folder / "server.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    httpd = module.serve("127.0.0.1", 0)
    thread = threading.Thread(target=httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)
    thread.start()
    yield folder, httpd.server_address[1]
    httpd.shutdown()


def request(port, method, path, body=None, headers=None):
    """(status, body) of one request."""
    status, _, body = exchange(port, method, path, body, headers)
    return status, body


def exchange(port, method, path, body=None, headers=None):
    """(status, "status reason", body): the reason is where the server says why it refused."""
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    conn.request(method, path, body=body, headers=headers or {})
    response = conn.getresponse()
    return response.status, f"{response.status} {response.reason}", response.read()


@pytest.mark.parametrize("path", ["/data/", "/data/single_1.csv", "/../server.py", "/%2e%2e/server.py",
                                  "/server.py", "/stimuli/", "/trials/../data/single_1.csv", "/answer_key.csv"])
def test_only_the_experiment_is_served(server, path):
    _, port = server
    _, line, body = exchange(port, "GET", path)
    assert line == "404 not part of the experiment" and b"paradigm,subject" not in body


def test_the_experiment_files_are_served(server):
    _, port = server
    for path in ("/", "/index.html", "/experiment.js", "/stimuli/clip_001.mp4", "/trials/single_3.json"):
        assert request(port, "GET", path)[0] == 200, path


@pytest.mark.parametrize("body, headers, refusal", [
    (b"x" * 1000, {"Content-Length": str(10 << 20)}, "413 answers of more than 1048576 bytes"),   # before it is read
    (b"\x89PNG\r\n\x1a\n\0\0\0garbage\xff", {}, "400 not a CSV file ('utf-8' codec can't decode byte 0x89"),
    (b"name,value\nx,1\n", {}, "400 the CSV lacks the columns paradigm, subject, trial, stimuli, response"),
    (answers(subject="4"), {}, "400 rows of another paradigm or subject than single 3"),
    (answers(rows=0), {}, "400 no answers in the CSV"),
    (answers(), {"Content-Length": "-5"}, "400 a Content-Length (bytes) is required"),
])
def test_bad_posts_are_refused_and_write_nothing(server, body, headers, refusal):
    folder, port = server
    assert exchange(port, "POST", "/save?paradigm=single&subject=3", body, headers)[1].startswith(refusal)
    assert sorted(p.name for p in (folder / "data").iterdir()) == ["single_1.csv"]


def test_a_post_without_content_length_is_refused(server):
    folder, port = server
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    conn.putrequest("POST", "/save?paradigm=single&subject=3")
    conn.endheaders()
    response = conn.getresponse()
    assert f"{response.status} {response.reason}" == "411 a Content-Length (bytes) is required"
    assert not (folder / "data" / "single_3.csv").exists()


def test_fifty_concurrent_saves_are_all_kept(server):
    folder, port = server
    bodies = [answers(tag=f"#{i}") for i in range(50)]
    with ThreadPoolExecutor(16) as pool:
        statuses = list(pool.map(lambda b: request(port, "POST", "/save?paradigm=single&subject=3", b)[0], bodies))
    assert statuses == [200] * 50
    saved = sorted((folder / "data").glob("single_3*.csv"))
    assert len(saved) == 50 and sorted(p.read_bytes() for p in saved) == sorted(bodies)
    assert not list((folder / "data").glob("*.part"))


def test_another_host_is_announced(tmp_path):
    import subprocess
    import sys

    proc = subprocess.Popen([sys.executable, str(SERVER), "0", "--host", "0.0.0.0"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        assert "warning: listening on 0.0.0.0" in proc.stderr.readline()
        assert proc.stdout.readline().startswith("serving ")
    finally:
        proc.terminate()
        proc.wait(10)
