"""Sphinx extension: phones get the stacked rendering of a figure, desktops the wide one.

A registered figure with a phone layout (``@figure(name, phone="rows")``, see
``stsbook.figures.web``) reaches the notebook as its wide PNG (``image/png``) with the phone
PNG in the output's metadata (``{"image/png": {"stsbook-phone-png": <base64>}}``), for plain
outputs and glued figures alike. The metadata also carries the wide PNG's smallest-text
record, stamped here into the written PNG when IPython's inline backend drew it without. myst-nb writes the wide PNG and makes an image node; this
extension writes the phone PNG beside it and wraps the two in a ``<picture>`` element::

    <picture><source media="(max-width: 600px)" srcset="_images/<phone>.png">
             <img src="_images/<wide>.png" ...></picture>

The browser fetches exactly one of them: the source whose media query matches, else the
``<img>``. So a page weighs what it weighed before, whatever the width, and the one ``<img>``
keeps the figure's alt text, caption, figure number (``paper_figures.py``) and link target.
The kernels draw phone renderings only when asked (``stsbook.figures.web.PHONE_ENV``): this
extension asks, for the kernels of the book build.
(Two ``<img>`` elements with one hidden by CSS would need ``loading="lazy"`` to save the
download, and would fetch both once anything makes images eager.) 600 px: above it the
content column is at least 570 px wide, where the wide figure's 11-px text still stands
>= 9 px tall; the phone rendering is made for the 342-px column of a 390-px phone.
"""
from __future__ import annotations

import base64
import hashlib
import os
import posixpath
from urllib.parse import quote

from dataclasses import replace

from docutils import nodes
from myst_nb.core.render import NbElementRenderer

from stsbook.figures.web import PHONE_ENV, PHONE_KEY, TEXT_KEY, text_record, with_text_chunk

#: the media query under which the phone rendering is shown
PHONE_MEDIA = "(max-width: 600px)"


class picture(nodes.General, nodes.Element):
    """A figure image with alternative sources: a ``phone_source`` child, then the image."""


class phone_source(nodes.image):
    """The phone rendering of the figure (an image node, so Sphinx copies the file)."""


_original_render_image = NbElementRenderer.render_image


def _render_image(self, data):
    meta = (data.output_metadata.get(data.mime_type) or {}) if data.mime_type == "image/png" else {}
    if meta.get(TEXT_KEY):
        wide = base64.b64decode(data.content)
        if text_record(wide) is None:  # drawn by IPython's inline backend: stamp the record on
            wide = with_text_chunk(wide, TEXT_KEY, meta[TEXT_KEY])
            data = replace(data, content=base64.b64encode(wide).decode("ascii"))
    out = _original_render_image(self, data)
    phone = meta.get(PHONE_KEY)
    if not phone or len(out) != 1:
        return out
    raw = base64.b64decode(phone)
    uri = self.write_file([f"{hashlib.sha256(raw).hexdigest()}.png"], raw, overwrite=False, exists_ok=True)
    return [picture("", phone_source(uri=uri), out[0])]


def _image_url(translator, node):
    """The URL of an image node in the written page (as Sphinx's HTML translator makes it)."""
    uri = node["uri"]
    if uri in translator.builder.images:
        uri = posixpath.join(translator.builder.imgpath, quote(translator.builder.images[uri]))
    return uri


def visit_picture_html(self, node):
    self.body.append("<picture>")


def depart_picture_html(self, node):
    self.body.append("</picture>")


def visit_phone_source_html(self, node):
    self.body.append(f'<source media="{PHONE_MEDIA}" srcset="{self.encode(_image_url(self, node))}">')
    raise nodes.SkipNode


def _pass(self, node):
    pass


def _skip(self, node):
    raise nodes.SkipNode


def setup(app):
    # the kernels that execute the chapters (children of this process) draw the phone renderings
    os.environ[PHONE_ENV] = "1"
    NbElementRenderer.render_image = _render_image
    others = {fmt: (_pass, _pass) for fmt in ("latex", "text", "man", "texinfo")}
    app.add_node(picture, html=(visit_picture_html, depart_picture_html), **others)
    app.add_node(phone_source, html=(visit_phone_source_html, None),
                 **{fmt: (_skip, None) for fmt in others})
    return {"version": "1.0", "parallel_read_safe": True, "parallel_write_safe": True}
