"""The report of a study (or a sweep): report.md and report.html with tables, figures, configs.

``build(folder)`` loads the folder's Dataset, draws every figure into ``figures/`` (a kind the
data cannot make is listed with the reason), writes the headline table (headline.py) and then
the two report files. Both link every figure by a path relative to the folder (PNG shown, PDF
and the plotted numbers as CSV linked), so the folder can be moved or archived whole. The
configs used follow: the study file, each part's sweep file with the overrides the study put on
it, and the resolved config of every headline point.
"""

from __future__ import annotations

import html
import os
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from blursim import dataset, headline, plots
from blursim.dataset import Dataset

REPORT_MD = "report.md"
REPORT_HTML = "report.html"
FIGURES_DIR = "figures"

PathLike = str | os.PathLike[str]


@dataclass
class Report:
    folder: Path
    dataset: Dataset
    headline: headline.Headline
    figures: list[plots.PlotResult] = field(default_factory=list)
    files: list[Path] = field(default_factory=list)


def _rel(path: Path, root: Path) -> str:
    return Path(os.path.relpath(path, root)).as_posix()


def _configs(ds: Dataset) -> list[tuple[str, str, str]]:
    """(title, file shown, text) of every config the study used."""
    out: list[tuple[str, str, str]] = []
    root = ds.root
    if ds.kind == "study":
        study_copy = root / "study.yaml"
        if study_copy.is_file():
            out.append((f"study file ({ds.meta.get('file', '')})", "study.yaml",
                        study_copy.read_text(encoding="utf-8")))
        for part in ds.meta.get("parts", []):
            copy = root / "parts" / part["name"] / "sweep.yaml"
            sets = part.get("overrides") or {}
            over = (" — with " + ", ".join(f"{k}={v}" for k, v in sets.items())
                    if sets else "")
            if part["name"] != "headline" and copy.is_file():
                out.append((f"part `{part['name']}`: {part['source']}{over}",
                            _rel(copy, root), copy.read_text(encoding="utf-8")))
            elif part["name"] == "headline" and sets:
                out.append(("part `headline` overrides", "study.json",
                            "\n".join(f"{k}: {v}" for k, v in sets.items()) + "\n"))
    else:
        copy = root / "sweep.yaml"
        if copy.is_file():
            out.append(("sweep file", "sweep.yaml", copy.read_text(encoding="utf-8")))
    rows = (ds.frame[ds.frame["part"] == "headline"] if "part" in ds.frame.columns
            and ds.kind == "study" else ds.unique())
    for _, r in rows.drop_duplicates("point.hash").iterrows():
        path = ds.point_dir(r) / dataset.RESOLVED
        if path.is_file():
            title = f"resolved config: {r['scene']}, {r['point.label']} (point {r['point.hash']})"
            out.append((title, _rel(path, root), path.read_text(encoding="utf-8")))
    return out


def _provenance(ds: Dataset) -> list[str]:
    f = ds.frame
    lines = []
    for col, name in (("provenance.blursim_version", "blursim version"),
                      ("provenance.git_revision", "git revision")):
        if col in f.columns:
            values = sorted({str(v) for v in f[col].dropna()})
            lines.append(f"{name}: {', '.join(values)}")
    lines.append(f"points: {f['point.hash'].nunique()} distinct, in {len(f)} rows"
                 + (f" over the parts {', '.join(dict.fromkeys(f['part']))}"
                    if "part" in f.columns else ""))
    if {"config.frame.width", "config.frame.height", "frame.spp"} <= set(f.columns):
        sizes = dict.fromkeys(
            f"{'scene size' if not w else f'{int(w)}x{int(h)}'}, {int(s)} spp"
            for w, h, s in zip(f["config.frame.width"], f["config.frame.height"],
                               f["frame.spp"], strict=True))
        lines.append(f"frame: {'; '.join(sizes)}")
    meta = ds.meta
    if meta.get("variant"):
        lines.append(f"variant: {meta['variant']}")
    if meta.get("sets"):
        lines.append("overrides for every point: "
                     + ", ".join(f"{k}={v}" for k, v in meta["sets"].items()))
    if meta.get("seconds") is not None:
        lines.append(f"study wall time up to the table: {meta['seconds']:.0f} s (the points' "
                     f"simulator wall times add up to {meta.get('points_seconds', 0):.0f} s)")
    return lines


def _markdown(rep: Report) -> str:
    ds, h = rep.dataset, rep.headline
    title = f"{ds.title}: report"
    out = [f"# {title}", ""]
    if ds.meta.get("description"):
        out += [ds.meta["description"], ""]
    out += [f"- {line}" for line in _provenance(ds)] + [""]
    if not h.rows.empty:
        out += ["## Headline table", "", headline.rows_markdown(h), "",
                "CSV: [headline.csv](headline.csv)", ""]
        if not h.ratios.empty:
            out += ["### Ratios", "", headline.ratios_markdown(h), "",
                    "CSV: [headline_ratios.csv](headline_ratios.csv)", ""]
        if h.notes:
            out += [*(f"- {n}" for n in h.notes), ""]
    out += ["## Figures", ""]
    for fig in rep.figures:
        out += [f"### {fig.title}", ""]
        out += [fig.description, ""]
        if fig.skipped:
            out += [f"*Skipped: {fig.skipped}.*", ""]
            continue
        links = {p.suffix[1:]: _rel(p, rep.folder) for p in fig.files}
        files = (f"Files: [PNG]({links['png']}), [PDF]({links['pdf']}), "
                 f"[data (CSV)]({links['csv']})")
        out += [f"![{fig.title}]({links['png']})", "", files, ""]
        out += [f"- {n}" for n in fig.notes] + ([""] if fig.notes else [])
    out += ["## Configs used", ""]
    for name, shown, text in _configs(ds):
        out += [f"### {name}", "", f"[{shown}]({shown})", "", "```yaml", text.rstrip("\n"),
                "```", ""]
    when = datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC")
    out += [f"*Written {when} by `python -m blursim report`.*", ""]
    return "\n".join(out)


CSS = """
body { font: 14px/1.45 system-ui, sans-serif; margin: 2em auto; max-width: 1400px;
       padding: 0 1.5em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 8px; }
th { background: #f3f3f3; } td.r { text-align: right; font-variant-numeric: tabular-nums; }
img { max-width: 100%; border: 1px solid #eee; }
pre { background: #f7f7f7; padding: 0.6em; overflow-x: auto; font-size: 12px; }
.skipped { color: #8a4b00; } .note { color: #555; font-size: 13px; }
"""


def _html_table(cells: headline.Cells) -> str:
    headers, rows, right = cells
    e = html.escape
    head = "".join(f"<th>{e(h)}</th>" for h in headers)
    body = "".join("<tr>" + "".join(
        f"<td{' class=r' if i in right else ''}>{e(c)}</td>" for i, c in enumerate(row))
        + "</tr>" for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _html(rep: Report) -> str:
    ds, h, e = rep.dataset, rep.headline, html.escape
    title = f"{ds.title}: report"
    out = [(f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(title)}</title>"
            f"<style>{CSS}</style></head><body><h1>{e(title)}</h1>")]
    if ds.meta.get("description"):
        out.append(f"<p>{e(ds.meta['description'])}</p>")
    out.append("<ul>" + "".join(f"<li>{e(x)}</li>" for x in _provenance(ds)) + "</ul>")
    if not h.rows.empty:
        out.append("<h2>Headline table</h2>" + _html_table(headline.rows_cells(h))
                   + "<p>CSV: <a href='headline.csv'>headline.csv</a></p>")
        if not h.ratios.empty:
            out.append("<h3>Ratios</h3>" + _html_table(headline.ratios_cells(h))
                       + "<p>CSV: <a href='headline_ratios.csv'>headline_ratios.csv</a></p>")
        if h.notes:
            out.append("<ul class=note>" + "".join(f"<li>{e(n)}</li>" for n in h.notes)
                       + "</ul>")
    out.append("<h2>Figures</h2>")
    for fig in rep.figures:
        out.append(f"<h3>{e(fig.title)}</h3><p>{e(fig.description)}</p>")
        if fig.skipped:
            out.append(f"<p class=skipped>Skipped: {e(fig.skipped)}.</p>")
            continue
        links = {p.suffix[1:]: _rel(p, rep.folder) for p in fig.files}
        out.append(f"<p><a href='{e(links['png'])}'><img src='{e(links['png'])}' "
                   f"alt='{e(fig.title)}'></a></p><p>Files: <a href='{e(links['png'])}'>PNG</a>, "
                   f"<a href='{e(links['pdf'])}'>PDF</a>, <a href='{e(links['csv'])}'>data "
                   f"(CSV)</a></p>")
        if fig.notes:
            out.append("<ul class=note>" + "".join(f"<li>{e(n)}</li>" for n in fig.notes)
                       + "</ul>")
    out.append("<h2>Configs used</h2>")
    for name, shown, text in _configs(ds):
        out.append(f"<details><summary>{e(name)} — <a href='{e(shown)}'>{e(shown)}</a>"
                   f"</summary><pre>{e(text)}</pre></details>")
    out.append(f"<p class=note>Written {datetime.now(UTC).strftime('%Y-%m-%d %H:%M UTC')} by "
               f"<code>python -m blursim report</code>.</p></body></html>")
    return "\n".join(out)


def build(folder: PathLike, *, ds: Dataset | None = None, **load_kw: Any) -> Report:
    """Figures, headline table and report files of a study (or sweep) folder."""
    ds = ds if ds is not None else dataset.load(folder, **load_kw)
    root = ds.root
    figures = plots.make_all(ds, root / FIGURES_DIR)
    h = headline.build(ds)
    images = next((f.figure for f in figures if f.kind == "images" and f.figure), None)
    files: list[Path] = []
    if not h.rows.empty:
        files += headline.write(h, root, ds.title,
                                _rel(images, root) if images is not None else None)
    rep = Report(root, ds, h, figures)
    (root / REPORT_MD).write_text(_markdown(rep), encoding="utf-8")
    (root / REPORT_HTML).write_text(_html(rep), encoding="utf-8")
    rep.files = files + [root / REPORT_MD, root / REPORT_HTML]
    return rep


def summary(rep: Report) -> str:
    lines = [f"report: {rep.folder / REPORT_HTML} and {REPORT_MD}"]
    for fig in rep.figures:
        if fig.skipped:
            lines.append(f"  {fig.kind}: skipped: {fig.skipped}")
        else:
            lines.append(f"  {fig.kind}: {', '.join(_rel(p, rep.folder) for p in fig.files)}")
    if not rep.headline.rows.empty:
        lines.append(f"  headline: {headline.HEADLINE_CSV}, {headline.RATIOS_CSV}, "
                     f"{headline.HEADLINE_MD}")
    return "\n".join(lines)
