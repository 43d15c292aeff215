"""The page layout of every exotendon report.html (sweep, forward, design, calibrate, batch,
uncertainty, validate), result first: the title, the headline (the answer in a sentence, and in
one line what deviates, if anything), the headline figure, a short table of the key quantities
per condition; then the other figures and tables; the inputs, the model's parameters and the
provenance last, each folded in a <details>. The page is self-contained (no script, no network:
its images are the PNG files of figures/ beside it, linked to their SVGs when --svg wrote them) and readable at a phone's width (viewport
meta, images and tables never wider than the screen). Standard library only.

The browser test (scripts/browser_test.sh) finds the headline by id="headline" and the headline
figure by id="headline-figure"."""

import html
import math

from plot_common import Request

STYLE = ("body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:70em;"
         "margin:0.8em auto;padding:0 0.8em;color:#222;line-height:1.4}"
         "h1{font-size:1.35em;margin:0.2em 0 0.3em}h2{font-size:1.15em;margin:1.4em 0 0.4em}"
         ".headline{font-size:1.1em;margin:0.3em 0}.deviation{color:#a03000;margin:0.2em 0}"
         ".scroll{overflow-x:auto;max-width:100%}"
         "table{border-collapse:collapse;margin:0.5em 0 1em;font-size:0.9em}"
         "th,td{border:1px solid #ccc;padding:0.2em 0.5em;text-align:left;vertical-align:top}"
         "th{background:#f0f0f0}figure{margin:0.8em 0 1.5em}"
         "figure img{max-width:100%;height:auto;border:1px solid #eee}"
         "figcaption{font-size:0.9em;color:#333}.warn{color:#a03000}"
         "details{margin:0.6em 0}summary{cursor:pointer;font-weight:bold}"
         "code{background:#f6f6f6;padding:0 0.2em}")


def esc(value):
    return html.escape(str(value), quote=True)


def fmt(value, digits=4):
    """A value as text: floats to `digits` significant digits, None as a dash."""
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if not math.isfinite(value):
            return str(value)
        return f"{value:.{digits}g}"
    if isinstance(value, list):
        return ", ".join(fmt(v, digits) for v in value) if value else "—"
    return str(value)


def table(header, rows, cls=None):
    """An HTML table of escaped cells, in a box that scrolls sideways on a narrow screen."""
    parts = [f'<div class="scroll"><table{f" class={esc(cls)!r}" if cls else ""}><thead><tr>']
    parts += [f"<th>{esc(h)}</th>" for h in header]
    parts.append("</tr></thead><tbody>")
    for row in rows:
        parts.append("<tr>" + "".join(f"<td>{esc(c)}</td>" for c in row) + "</tr>")
    parts.append("</tbody></table></div>")
    return "".join(parts)


def figure(number, stem, title, caption, headline=False):
    """A figure of figures/: its PNG inline, linked to its SVG when the SVGs were asked for
    (--svg, plot_common.Request), else to the PNG itself."""
    ident = "headline-figure" if headline else esc(stem)
    png, svg = f"figures/{esc(stem)}.png", f"figures/{esc(stem)}.svg"
    files = (f'<a href="{svg}">SVG</a>, ' if Request.svg else "") + f'<a href="{png}">PNG</a>'
    return (f'<figure id="{ident}" data-stem="{esc(stem)}">'
            f'<a href="{svg if Request.svg else png}">'
            f'<img src="{png}" alt="{esc(title)}"></a>'
            f"<figcaption><b>Figure {number}. {esc(title)}.</b> {esc(caption)} "
            f"({files})</figcaption></figure>")


def folded(summary, body):
    """A section folded away: the inputs, the model's parameters, the provenance."""
    return f"<details><summary>{esc(summary)}</summary>{body}</details>"


def page(title, headline, deviations, figures, key_table, middle=(), folds=()):
    """The report as text.
    headline    the answer, one sentence (plain text, escaped here);
    deviations  lines of plain text on what deviates (empty: nothing is said);
    figures     (stem, title, caption) in order, the first being the headline figure;
    key_table   HTML of the short table of key quantities per condition (table());
    middle      HTML blocks after the other figures (full tables, warnings, evidence);
    folds       (summary, HTML) pairs folded in <details> at the end."""
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           '<meta name="viewport" content="width=device-width, initial-scale=1">',
           f"<title>{esc(title)}</title><style>{STYLE}</style></head><body>",
           f"<h1>{esc(title)}</h1>", f'<p class="headline" id="headline">{esc(headline)}</p>']
    out += [f'<p class="deviation">{esc(line)}</p>' for line in deviations]
    numbered = list(enumerate(figures, start=1))
    if numbered:
        n, (stem, fig_title, caption) = numbered[0]
        out.append(figure(n, stem, fig_title, caption, headline=True))
    out.append(key_table)
    if len(numbered) > 1:
        out.append("<h2>Figures</h2>")
        out += [figure(n, *f) for n, f in numbered[1:]]
    out += list(middle)
    out += [folded(summary, body) for summary, body in folds]
    out.append("</body></html>\n")
    return "\n".join(out)
