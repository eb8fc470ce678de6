"""`motiongen data download` against a local HTTP server on 127.0.0.1 (Range requests, bounded)."""

import hashlib
import http.server
import io
import threading
import zipfile

import pytest

from motiongen.mocap.download import DownloadError, download


def _archive() -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        z.writestr("allasfamc/all_asfamc/subjects/02/02.asf", "x" * 50000)
    return buf.getvalue()


class _Handler(http.server.BaseHTTPRequestHandler):
    payload = b""
    cut_after = None  # serve only this many bytes once, then close (simulates a dropped link)
    requests = []

    def do_GET(self):
        self.requests.append(self.headers.get("Range"))
        data = self.payload
        start = 0
        rng = self.headers.get("Range")
        if rng:
            start = int(rng.split("=")[1].split("-")[0])
            if start >= len(data):
                self.send_response(416)
                self.end_headers()
                return
            self.send_response(206)
            self.send_header("Content-Range", f"bytes {start}-{len(data) - 1}/{len(data)}")
        else:
            self.send_response(200)
        body = data[start:]
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        if type(self).cut_after is not None:
            self.wfile.write(body[: type(self).cut_after])
            type(self).cut_after = None
            self.wfile.flush()
            self.connection.shutdown(2)
            return
        self.wfile.write(body)

    def log_message(self, *args):
        pass


@pytest.fixture
def server():
    _Handler.payload = _archive()
    _Handler.requests = []
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Handler)
    t = threading.Thread(target=httpd.serve_forever, daemon=True)
    t.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/allasfamc.zip"
    httpd.shutdown()


def test_download_verifies(server, tmp_path):
    sha = hashlib.sha256(_Handler.payload).hexdigest()
    path = download(server, tmp_path, sha256=sha, progress=False, timeout=5)
    assert path.read_bytes() == _Handler.payload
    assert not (tmp_path / "allasfamc.zip.part").exists()


def test_download_resumes_after_a_dropped_connection(server, tmp_path):
    _Handler.cut_after = 1000
    with pytest.raises(DownloadError, match="rerun"):
        download(server, tmp_path, progress=False, timeout=5)
    assert (tmp_path / "allasfamc.zip.part").stat().st_size == 1000
    path = download(server, tmp_path, progress=False, timeout=5)
    assert path.read_bytes() == _Handler.payload
    assert _Handler.requests[-1] == "bytes=1000-"


def test_download_rejects_a_wrong_checksum(server, tmp_path):
    with pytest.raises(DownloadError, match="SHA-256"):
        download(server, tmp_path, sha256="0" * 64, progress=False, timeout=5)
    assert not (tmp_path / "allasfamc.zip").exists()
