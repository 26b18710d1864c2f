"""The one document writer of the reports: a report is built once, as a list of blocks, and
written twice, as DIR/report.md and DIR/index.html.

    doc = Document("sphrock verification report", embed_images=True)
    doc.h("Summary")
    doc.p("Text with `code` and **bold** spans.")
    doc.table(["check", "verdict", "plot"], [["kirsch", "PASS", Thumb("plots/kirsch.png")]])
    doc.figure("plots/kirsch.png", "caption")
    doc.write("reports/verify")

Images are paths relative to the output directory. With embed_images the HTML page carries every
figure as base64 PNG (one self-contained file) and table thumbnails as small embedded copies
that link to the figure further down the page; without it the page refers to the PNG files
beside it. Table cells that hold a verdict word (PASS, FAIL, known miss, unexpected pass,
reproduced, not reproduced, ...) are coloured by it in the HTML.
"""
import base64
import html
import math
import os
import re

THUMB_WIDTH = 200  # px, thumbnails in tables

# Verdict words and their colour class in the HTML (matched on a cell's start).
_VERDICT_CLASSES = (
    ("unexpected pass", "warn"), ("known miss", "known"), ("not reproduced", "bad"),
    ("not measured", "info"), ("not run", "info"), ("reproduced", "good"), ("PASS", "good"),
    ("FAIL", "bad"), ("MISS", "bad"), ("info", "info"), ("as documented", "good"),
)


def fmt(v, digits=4):
    """A number for a table cell: digits significant figures, "-" for None or NaN."""
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}g}"


def verdict_class(text):
    """The HTML class of a verdict cell, or '' for any other text."""
    for word, cls in _VERDICT_CLASSES:
        if text == word or text.startswith(word + " ") or text.startswith(word + ":") \
                or text.startswith(word + " ("):
            return cls
    return ""


class Thumb:
    """A table cell showing a figure small: a link in Markdown, a thumbnail in HTML."""

    def __init__(self, path, caption=""):
        self.path, self.caption = path, caption

    def __str__(self):
        return self.path


class Link:
    """A table cell or paragraph part that links somewhere (a path or an #anchor)."""

    def __init__(self, text, href):
        self.text, self.href = text, href

    def __str__(self):
        return self.text


def anchor(path):
    """The HTML id of a figure: 'fig-' and its file name without the extension."""
    return "fig-" + re.sub(r"[^A-Za-z0-9_-]", "-", os.path.splitext(os.path.basename(path))[0])


def _inline_html(text):
    """Escapes text and renders its `code` and **bold** spans."""
    t = html.escape(text)
    t = re.sub(r"`([^`]+)`", r"<code>\1</code>", t)
    return re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", t)


def _md_cell(c):
    if isinstance(c, Thumb):
        return f"[{c.caption or os.path.basename(c.path)}]({c.path})"
    if isinstance(c, Link):
        return f"[{c.text}]({c.href})"
    return ("" if c is None else str(c)).replace("|", "/").replace("\n", " ")


class Document:
    CSS = ("body{font-family:sans-serif;max-width:1300px;margin:2em auto;padding:0 1em}"
           "table{border-collapse:collapse;font-size:13px;margin-bottom:1em}"
           "td,th{border:1px solid #bbb;padding:3px 6px;vertical-align:top}th{background:#eee}"
           "td.num{text-align:right;font-family:monospace}"
           ".good{background:#dfd}.bad{background:#fbb;font-weight:bold}.known{background:#fe9}"
           ".warn{background:#fc8;font-weight:bold}.info{background:#eef}"
           "figure{display:inline-block;margin:4px;max-width:48%}figure img{max-width:100%}"
           "img.thumb{width:" + str(THUMB_WIDTH) + "px}"
           "pre{background:#f4f4f4;padding:.5em;overflow-x:auto}")

    def __init__(self, title, embed_images=False):
        self.title = title
        self.embed_images = embed_images
        self.blocks = []  # (kind, payload)

    # ---- building
    def h(self, text, level=2):
        self.blocks.append(("h", (level, text)))

    def p(self, text):
        self.blocks.append(("p", text))

    def bullets(self, items):
        if items:
            self.blocks.append(("ul", list(items)))

    def code(self, text):
        self.blocks.append(("code", text))

    def markdown_block(self, text):
        """Text that is already Markdown (a program's table): as is in report.md, preformatted
        in index.html."""
        self.blocks.append(("md", text))

    def table(self, head, rows):
        self.blocks.append(("table", (list(head), [list(r) for r in rows])))

    def figure(self, path, caption=""):
        self.blocks.append(("img", (path, caption)))

    # ---- Markdown
    def markdown(self):
        out = [f"# {self.title}", ""]
        for kind, x in self.blocks:
            if kind == "h":
                out += ["#" * x[0] + " " + x[1], ""]
            elif kind == "p":
                out += [x, ""]
            elif kind == "ul":
                out += ["- " + i for i in x] + [""]
            elif kind == "code":
                out += ["```", x, "```", ""]
            elif kind == "md":
                out += [x, ""]
            elif kind == "table":
                head, rows = x
                out.append("| " + " | ".join(head) + " |")
                out.append("|" + "---|" * len(head))
                out += ["| " + " | ".join(_md_cell(c) for c in r) + " |" for r in rows]
                out.append("")
            elif kind == "img":
                out += [f"![{x[1]}]({x[0]})", ""]
        return "\n".join(out)

    # ---- HTML
    def _src(self, directory, path, thumb=False):
        """The img src of a figure: its path, or (embedded) its base64 data."""
        if not self.embed_images:
            return html.escape(path)
        full = os.path.join(directory, path)
        if thumb:
            full = _thumbnail(directory, path)
        try:
            with open(full, "rb") as f:
                return "data:image/png;base64," + base64.b64encode(f.read()).decode()
        except OSError:
            return html.escape(path)

    def _html_cell(self, directory, c, figures):
        e = html.escape
        if isinstance(c, Thumb):
            href = "#" + anchor(c.path) if (self.embed_images and c.path in figures) else c.path
            return (f"<td><a href='{e(href)}'><img class=thumb alt='{e(c.caption)}' "
                    f"title='{e(c.caption)}' src='{self._src(directory, c.path, True)}'></a></td>")
        if isinstance(c, Link):
            return f"<td><a href='{e(c.href)}'>{e(c.text)}</a></td>"
        t = "" if c is None else str(c)
        if isinstance(c, (int, float)) and not isinstance(c, bool):
            return f"<td class=num>{e(t)}</td>"
        cls = verdict_class(t)
        return f"<td class={cls}>{_inline_html(t)}</td>" if cls else f"<td>{_inline_html(t)}</td>"

    def html(self, directory="."):
        e = html.escape
        figures = {x[0] for kind, x in self.blocks if kind == "img"}
        out = ["<!doctype html><html><head><meta charset='utf-8'>",
               f"<title>{e(self.title)}</title><style>{self.CSS}</style></head><body>",
               f"<h1>{e(self.title)}</h1>"]
        for kind, x in self.blocks:
            if kind == "h":
                out.append(f"<h{x[0]}>{e(x[1])}</h{x[0]}>")
            elif kind == "p":
                out.append(f"<p>{_inline_html(x)}</p>")
            elif kind == "ul":
                out.append("<ul>" + "".join(f"<li>{_inline_html(i)}</li>" for i in x) + "</ul>")
            elif kind in ("code", "md"):
                out.append(f"<pre>{e(x)}</pre>")
            elif kind == "table":
                head, rows = x
                out.append("<table><tr>" + "".join(f"<th>{e(h)}</th>" for h in head) + "</tr>")
                for r in rows:
                    out.append("<tr>" + "".join(self._html_cell(directory, c, figures) for c in r)
                               + "</tr>")
                out.append("</table>")
            elif kind == "img":
                out.append(f"<figure id='{anchor(x[0])}'><img alt='{e(x[1])}' "
                           f"src='{self._src(directory, x[0])}'><figcaption>{e(x[1])}"
                           "</figcaption></figure>")
        out.append("</body></html>")
        return "\n".join(out)

    def write(self, directory):
        """Writes DIR/report.md and DIR/index.html (each replaced atomically)."""
        os.makedirs(directory, exist_ok=True)
        for name, text in (("report.md", self.markdown()), ("index.html", self.html(directory))):
            tmp = os.path.join(directory, name + ".tmp")
            with open(tmp, "w") as f:
                f.write(text + "\n")
            os.replace(tmp, os.path.join(directory, name))


def _thumbnail(directory, path):
    """A small copy of DIR/path under DIR/thumbs/ (made once per write); the original path
    when it cannot be made."""
    src = os.path.join(directory, path)
    dst = os.path.join(directory, "thumbs", os.path.basename(path))
    try:
        if not os.path.exists(dst) or os.path.getmtime(dst) < os.path.getmtime(src):
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.image as mimage
            os.makedirs(os.path.dirname(dst), exist_ok=True)
            mimage.thumbnail(src, dst, scale=0.3)
        return dst
    except (OSError, ValueError):
        return src
