"""Download the CMU mocap archive: resumable (HTTP Range), verified (SHA-256 and zip check), with a progress bar."""

from __future__ import annotations

import os
import urllib.error
import urllib.request
import zipfile
from pathlib import Path

from motiongen.errors import MotiongenError

CMU_ALLASFAMC_URL = "http://mocap.cs.cmu.edu/allasfamc.zip"
CHUNK = 1 << 16


class DownloadError(MotiongenError):
    """A download failed or did not verify."""


def _sha256(path: Path) -> str:
    from motiongen.fileio import sha256_file

    return sha256_file(path)


def download(url: str, dest: str | Path, *, sha256: str | None = None, timeout: float = 30.0, progress: bool = True) -> Path:
    """Fetch ``url`` into folder ``dest``; resume a previous partial download (``<name>.part``).

    The finished file is verified (SHA-256 when given; a zip archive must pass its CRC test) before
    it is renamed into place, so a file under its final name is always complete.
    """
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    name = Path(urllib.request.urlparse(url).path).name or "download.bin"
    final = dest / name
    part = dest / (name + ".part")
    if final.exists() and (sha256 is None or _sha256(final) == sha256.lower()):
        return final
    have = part.stat().st_size if part.exists() else 0
    req = urllib.request.Request(url, headers={"Range": f"bytes={have}-"} if have else {})
    try:
        resp = urllib.request.urlopen(req, timeout=timeout)
    except urllib.error.HTTPError as e:
        if e.code == 416 and have:  # already complete
            resp = None
        else:
            raise DownloadError(f"download of {url} failed: HTTP {e.code} {e.reason}") from None
    except (urllib.error.URLError, OSError) as e:
        raise DownloadError(f"download of {url} failed: {getattr(e, 'reason', e)}; rerun the same command to resume") from None
    if resp is not None:
        resumed = resp.status == 206
        if not resumed:
            have = 0
        total = resp.headers.get("Content-Length")
        total = int(total) + have if total is not None else None
        from tqdm import tqdm

        bar = tqdm(total=total, initial=have, unit="B", unit_scale=True, desc=name, disable=not progress)
        try:
            with open(part, "ab" if resumed else "wb") as f:
                while True:
                    block = resp.read(CHUNK)
                    if not block:
                        break
                    f.write(block)
                    bar.update(len(block))
        except (urllib.error.URLError, OSError) as e:
            raise DownloadError(f"download of {url} interrupted: {e}; rerun the same command to resume") from None
        finally:
            bar.close()
            resp.close()
        if total is not None and part.stat().st_size != total:
            raise DownloadError(f"download of {url} is incomplete ({part.stat().st_size} of {total} bytes); rerun to resume")
    if sha256 is not None and _sha256(part) != sha256.lower():
        part.unlink()
        raise DownloadError(f"{name}: SHA-256 does not match the expected {sha256}; the partial file was removed, rerun to fetch again")
    if name.lower().endswith(".zip"):
        try:
            with zipfile.ZipFile(part) as z:
                bad = z.testzip()
        except zipfile.BadZipFile:
            bad = "(not a zip archive)"
        if bad is not None:
            part.unlink()
            raise DownloadError(f"{name}: archive is corrupt at {bad}; the partial file was removed, rerun to fetch again")
    os.replace(part, final)
    return final
