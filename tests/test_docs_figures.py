"""The site's figures and videos: a figure wider than the text column opens at full size on a click, and the
videos are small H.264 files every browser plays (docs/contributing.md, "Figures")."""

import re

import pytest
from PIL import Image

from conftest import ROOT

DOCS = ROOT / "docs"
PAGES = sorted(p for p in DOCS.rglob("*.md") if "api" not in p.relative_to(DOCS).parts)
COLUMN = 685  # pixels: the width of the theme's text column, at which wider images are shown shrunk
IMAGE = re.compile(r"(\[)?!\[[^\]]*\]\(([^)\s]+\.png)\)(\]\(([^)\s]+)\))?")
VIDEO = re.compile(r'<(?:video|source)[^>]*\bsrc="([^"]+)"')
CODE = re.compile(r"`[^`\n]*`")  # inline code: an example, not a figure


def _images(page):
    """(file, linked to) of every PNG the page shows; linked to is None for an image that is not a link."""
    for match in IMAGE.finditer(CODE.sub("", page.read_text())):
        yield (page.parent / match[2]).resolve(), (page.parent / match[4]).resolve() if match[1] and match[3] else None


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(DOCS)))
def test_a_figure_wider_than_the_column_links_to_its_full_size_file(page):
    for image, link in _images(page):
        assert image.exists(), f"{page.name}: {image.name} is missing"
        if Image.open(image).size[0] > COLUMN:
            assert link == image, f"{page.name}: {image.name} is over {COLUMN} px wide: [![...]({image.name})]({image.name})"


def test_every_video_on_the_site_is_a_small_h264_mp4():
    """A page X.md is served as X/index.html, so a video's src is relative to X/ (../clip.mp4 is docs/clip.mp4)."""
    videos = {(page.parent / page.stem / src).resolve() for page in PAGES for src in VIDEO.findall(page.read_text())}
    assert videos, "no <video> on the site"
    for video in videos:
        data = video.read_bytes()
        assert video.suffix == ".mp4" and data[4:8] == b"ftyp" and len(data) <= 1_000_000, video.name
        assert b"avc1" in data, f"{video.name} is not H.264"
