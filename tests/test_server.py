"""The experiment server on the loopback interface: it serves the experiment and nothing else,
and saves only well-formed answers of at most 1 MB, every one of them."""

import http.client
import importlib.util
import os
import shutil
import socket
import threading
from concurrent.futures import ThreadPoolExecutor

import pytest

from conftest import REPO

SERVER = REPO / "src" / "speechmorph" / "turing" / "web" / "server.py"


def answers(paradigm="single", subject="3", rows=2, tag="") -> bytes:
    lines = ["paradigm,subject,trial,stimuli,response,task,expected"]
    lines += [f"{paradigm},{subject},{t},clip_00{t}.mp4{tag},r,response," for t in range(rows)]
    return ("\n".join(lines) + "\n").encode()


@pytest.fixture
def server(tmp_path):
    """A copy of server.py serving a small experiment folder, saving to ``answers/`` beside it;
    yields (answers folder, port)."""
    folder, data = tmp_path / "export" / "experiment", tmp_path / "answers"
    for sub in ("stimuli", "trials", "jspsych"):
        (folder / sub).mkdir(parents=True)
    data.mkdir()
    shutil.copy(SERVER, folder / "server.py")
    (folder / "index.html").write_text("<html></html>")
    (folder / "experiment.js").write_text("// js")
    (folder / "stimuli" / "clip_001.mp4").write_bytes(b"\0" * 100)
    (folder / "trials" / "single_3.json").write_text("[]")
    (data / "single_1.csv").write_bytes(answers(subject="1"))
    (tmp_path / "export" / "answer_key.csv").write_text("clip,utterance,kind\nclip_001.mp4,u,real\n")
    spec = importlib.util.spec_from_file_location("experiment_server", folder / "server.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    httpd = module.serve("127.0.0.1", 0, data=str(data))
    thread = threading.Thread(target=httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)
    thread.start()
    yield data, httpd.server_address[1]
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
    (b"name,value\nx,1\n", {}, "400 the CSV lacks the columns paradigm, subject, task, response"),
    (answers(subject="4"), {}, "400 rows of another paradigm or subject than single 3"),
    (answers(rows=0), {}, "400 no answers in the CSV"),
    (answers(), {"Content-Length": "-5"}, "400 a Content-Length (bytes) is required"),
    (answers()[:-13] + b",,response,\n", {}, "400 row 2 of the CSV is incomplete"),
    (answers() + b"single,3,2,,r,response,\n", {}, "400 row 3 of the CSV is incomplete"),   # an answer without its clip
])
def test_bad_posts_are_refused_and_write_nothing(server, body, headers, refusal):
    data, port = server
    assert exchange(port, "POST", "/save?paradigm=single&subject=3", body, headers)[1].startswith(refusal)
    assert sorted(p.name for p in data.iterdir()) == ["single_1.csv"]


def test_consent_check_and_attention_rows_need_no_clip(server):
    """The rows of the consent form, the media check and the attention checks show no clip of the
    test: they are saved with the answers (the analysis applies the exclusion rule to them)."""
    data, port = server
    body = answers(paradigm="lipreading") + (b'lipreading,3,,,"{""consent"": ""yes""}",consent,\n'
                                             b"lipreading,3,,,1,media_check,1\nlipreading,3,5,,k,attention,k\n")
    line = exchange(port, "POST", "/save?paradigm=lipreading&subject=3", body)[1]
    assert line.startswith("200"), line
    assert (data / "lipreading_3.csv").read_bytes() == body


def test_a_post_cut_short_is_refused_and_writes_nothing(server):
    """The connection closes after half of the Content-Length: nothing is saved (at 8766ae5 the
    server answered 200 and kept the first half as the subject's answers)."""
    data, port = server
    body = answers(rows=40)
    with socket.create_connection(("127.0.0.1", port), timeout=30) as sock:
        sock.sendall(f"POST /save?paradigm=single&subject=3 HTTP/1.1\r\nHost: x\r\n"
                     f"Content-Length: {len(body)}\r\n\r\n".encode() + body[:len(body) // 2])
        sock.shutdown(socket.SHUT_WR)
        reply = sock.makefile("rb").readline().decode()
    assert reply.startswith(f"HTTP/1.0 400 the answers ended after {len(body) // 2} of their {len(body)} bytes "
                            "(Content-Length)")
    assert sorted(p.name for p in data.iterdir()) == ["single_1.csv"]


def test_a_long_subject_id_is_refused_and_leaves_nothing(server):
    """At 8766ae5 a 300-digit id dropped the connection and left a ``tmp*.part`` file behind."""
    data, port = server
    subject = "7" * 300
    line = exchange(port, "POST", f"/save?paradigm=single&subject={subject}", answers(subject=subject))[1]
    assert line.startswith("400 POST /save?paradigm=<single|fast|double|lipreading>&subject=<n> (n: 1 to 12 digits)")
    assert sorted(p.name for p in data.iterdir()) == ["single_1.csv"]


def test_a_symbolic_link_out_of_the_experiment_is_not_served(server, tmp_path):
    """A link planted in stimuli/ to the answer key beside the experiment folder is 404."""
    _, port = server
    (tmp_path / "export" / "experiment" / "stimuli" / "clip_002.mp4").symlink_to(tmp_path / "export" / "answer_key.csv")
    _, line, body = exchange(port, "GET", "/stimuli/clip_002.mp4")
    assert line == "404 not part of the experiment" and b"real" not in body


def test_a_save_that_fails_answers_500_and_leaves_nothing(server, monkeypatch):
    """A write that fails part-way (here the rename; a full disk fails the same way) is a 500
    and leaves no temporary file in the answers folder."""
    data, port = server

    def failing_replace(src, dst):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", failing_replace)
    line = exchange(port, "POST", "/save?paradigm=single&subject=3", answers())[1]
    assert line == "500 the answers could not be saved (No space left on device)"
    assert sorted(p.name for p in data.iterdir()) == ["single_1.csv"]


def test_a_post_without_content_length_is_refused(server):
    data, port = server
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    conn.putrequest("POST", "/save?paradigm=single&subject=3")
    conn.endheaders()
    response = conn.getresponse()
    assert f"{response.status} {response.reason}" == "411 a Content-Length (bytes) is required"
    assert not (data / "single_3.csv").exists()


def test_fifty_concurrent_saves_are_all_kept(server):
    data, port = server
    bodies = [answers(tag=f"#{i}") for i in range(50)]
    with ThreadPoolExecutor(16) as pool:
        statuses = list(pool.map(lambda b: request(port, "POST", "/save?paradigm=single&subject=3", b)[0], bodies))
    assert statuses == [200] * 50
    saved = sorted(data.glob("single_3*.csv"))
    assert len(saved) == 50 and sorted(p.read_bytes() for p in saved) == sorted(bodies)
    assert not list(data.glob("*.part")) and not list(data.glob(".*.part"))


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
