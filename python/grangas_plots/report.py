"""report.html: a one-page, self-contained HTML report of a run or a sweep — the parameters, the
key numbers against theory, and the figures (PNG embedded as base64, with links to the PDFs).
It uses no scripts and no external resources, so any browser renders it from file://."""
import base64
import html
import os
from pathlib import Path

from grangas import theory
from grangas_plots.report_tables import key_number_rows, parameter_rows, table, warning_items

CSS = """
body { font-family: sans-serif; margin: 1.2em auto; max-width: 1180px; color: #222; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; } h2 { font-size: 1.15em; margin-top: 1.4em; }
table { border-collapse: collapse; font-size: 12px; margin: 0.5em 0; }
th, td { border: 1px solid #ccc; padding: 3px 6px; text-align: right; vertical-align: top; }
th { background: #eef2f7; } td:first-child, th:first-child { text-align: left; }
.th { color: #1a5fb4; font-size: 11px; }
.figs { display: grid; grid-template-columns: repeat(2, 1fr); gap: 14px; }
figure { margin: 0; border: 1px solid #ddd; padding: 6px; background: #fff; }
figure img { width: 100%; height: auto; } figcaption { font-size: 12px; }
.note { color: #555; font-size: 11px; } .skip { color: #8a4b00; } .fail { color: #b00; }
.warn { color: #b35c00; font-weight: bold; }
"""


def _figure_html(out_dir, entry):
    png = Path(out_dir) / entry["files"]["png"]
    data = base64.b64encode(png.read_bytes()).decode("ascii")
    links = " ".join(f'<a href="{html.escape(f)}">{k.upper()}</a>'
                     for k, f in entry["files"].items())
    notes = "".join(f'<div class="note">{html.escape(n)}</div>' for n in entry.get("notes", []))
    return (f'<figure id="fig{entry["number"]}"><img alt="Fig. {entry["number"]}" '
            f'src="data:image/png;base64,{data}"><figcaption><b>Fig. {entry["number"]}</b> '
            f'&mdash; {html.escape(entry["title"])} ({links}){notes}</figcaption></figure>')


def write_report(out_dir, sel, index, title=None):
    """Writes out_dir/report.html from the Selection and the figures index; returns its path."""
    out_dir = Path(out_dir)
    runs = sel.runs
    title = title or (f"run {runs[0].path.name}" if len(runs) == 1 else
                      f"{len(runs)} runs ({os.path.basename(os.path.commonpath([str(r.path) for r in runs])) or '/'})")
    parts = [f"<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
             f"<title>grangas report: {html.escape(title)}</title><style>{CSS}</style></head><body>",
             f"<h1>grangas report: {html.escape(title)}</h1>",
             "<p>Homogeneously heated granular gas after Moon, Shattuck &amp; Swift, PRE 64, "
             "031303 (2001). Methods: " + ", ".join(m.upper() for m in sel.methods) +
             f". &nu;<sub>0</sub> = {theory.NU0:.5f} (N = 95,495 in L = 105.3). Means are given "
             "&plusmn; their standard error (blocking analysis, docs/measurements.md), with the "
             "standard deviation over the data sets (the paper's error bars) beneath.</p>",
             "<h2>Parameters</h2>", table(*parameter_rows(runs, out_dir), "params"),
             "<h2>Key numbers against theory</h2>",
             "<p class=\"note\">Measured mean &plusmn; standard error (<span class=\"warn\">*"
             "</span>: correlated data sets, the error from blocking; <span class=\"warn\">"
             "&ge;</span>: no blocking plateau, a lower bound), std over data sets beneath; "
             "<span class=\"th\">blue: theory</span> (Enskog &omega; and p/(nT); a<sub>2</sub>"
             "<sup>HS</sup> of Eq. 12 with the corrected (1 &minus; e) numerator and a<sub>2"
             "</sub><sup>MM</sup> of Eq. 16). a<sub>k</sub> by Eq. 20. &beta;: exponent of the "
             "tail fit ln f&#771; = C &minus; A c<sup>&beta;</sup>. &alpha;: "
             "&lang;v<sub>1&#8741;</sub>v<sub>2&#8741;</sub>&rang; ~ r<sup>&minus;(1+&alpha;)"
             "</sup>. Contact values are &lang;v<sub>1&#8741;</sub>v<sub>2&#8741;</sub>&rang;/T "
             "at r = &sigma; (twice the paper's &lang;c<sub>1&#8741;</sub>c<sub>2&#8741;</sub>"
             "&rang;).</p>",
             table(*key_number_rows(runs), "numbers"),
             "<h2>Warnings</h2>",
             ("<ul>" + "".join(warning_items(runs)) + "</ul>") if warning_items(runs)
             else "<p class=\"note\">none</p>",
             "<h2>Figures</h2><div class=\"figs\">"]
    parts += [_figure_html(out_dir, e) for e in index["drawn"]]
    parts.append("</div>")
    if index["skipped"] or index["failed"]:
        parts.append("<h2>Figures not drawn</h2><ul>")
        parts += [f'<li class="skip">Fig. {e["number"]} ({html.escape(e["name"])}): '
                  f'{html.escape(e["reason"])}</li>' for e in index["skipped"]]
        parts += [f'<li class="fail">Fig. {e["number"]} ({html.escape(e["name"])}) failed: '
                  f'{html.escape(e["reason"])}</li>' for e in index["failed"]]
        parts.append("</ul>")
    notes = index.get("notes", []) + index.get("problems", [])
    if notes:
        parts.append("<h2>Notes</h2><ul>" +
                     "".join(f'<li class="note">{html.escape(n)}</li>' for n in notes) + "</ul>")
    parts.append("</body></html>\n")
    path = out_dir / "report.html"
    path.write_text("".join(parts))
    return path
