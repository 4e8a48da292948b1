"""What every figure script of rfptbench shares: matplotlib without a display, one look
(fonts, grid, resolution, reproducible SVG ids), one line style per controller, and files
written under a temporary name and renamed, so that no half-written figure or caption list
is ever left behind.

  from figure_style import plt, style, save, write_json
"""
import json
import os
import tempfile

import matplotlib

matplotlib.use("Agg")  # no display: render to files only
import matplotlib.pyplot as plt  # noqa: E402  (after use("Agg"))

plt.rcParams.update({"font.size": 9, "axes.grid": True, "grid.alpha": 0.3,
                     "figure.dpi": 100, "savefig.dpi": 110, "legend.fontsize": 8,
                     "svg.hashsalt": "rfptbench"})

# One style per controller: colour, marker and dash pattern all differ, so that lines
# lying on top of each other stay visible (the markers of one show through the dashes of
# another).
COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown",
           "tab:pink", "tab:gray", "tab:olive", "tab:cyan"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*", "<", ">"]
DASHES = ["-", "--", "-.", ":", (0, (5, 1, 1, 1)), (0, (3, 1, 1, 1, 1, 1)), (0, (1, 1))]


def colour_of(i):
    return COLOURS[i % len(COLOURS)]


def style(i):
    """The i-th controller's colour, marker and line style, as plot() keywords."""
    return dict(color=colour_of(i), marker=MARKERS[i % len(MARKERS)],
                linestyle=DASHES[i % len(DASHES)])


def save(fig, out_dir, stem, tight_bbox=True):
    """out_dir/stem.png and .svg, each under a temporary name, then renamed (readable by
    all, as a web server of the results page needs). tight_bbox=False: the figure's own
    layout, for a caller that laid it out itself."""
    for ext in ("png", "svg"):
        fd, tmp = tempfile.mkstemp(dir=out_dir, prefix=f".{stem}.", suffix="." + ext)
        try:
            with os.fdopen(fd, "wb") as f:
                fig.savefig(f, format=ext, bbox_inches="tight" if tight_bbox else None)
            os.chmod(tmp, 0o644)
            os.replace(tmp, os.path.join(out_dir, f"{stem}.{ext}"))
        except BaseException:
            os.unlink(tmp)
            raise
    plt.close(fig)


def write_json(path, doc):
    """`doc` as indented JSON at `path`, written under a temporary name, then renamed."""
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path) or ".", suffix=".json")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            json.dump(doc, f, indent=1, ensure_ascii=False)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
