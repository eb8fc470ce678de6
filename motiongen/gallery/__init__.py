"""The review gallery: ``OUT_DIR/index.html``, an offline page that plays every clip of a batch.

See :func:`motiongen.gallery.build.write_gallery` and ``motiongen gallery --help``.
"""

from motiongen.gallery.build import GalleryResult, write_gallery

__all__ = ["GalleryResult", "write_gallery"]
