"""The report of a study (or a sweep): report.md and report.html with tables, figures, configs.

``build(folder)`` loads the folder's Dataset, draws every figure into ``figures/`` (a kind the
data cannot make is listed with the reason), writes the headline table (headline.py) and then
the two report files. Both link every figure by a path relative to the folder (PNG shown, PDF
and the plotted numbers as CSV linked), so the folder can be moved or archived whole. The
configs used follow: the study file, each part's sweep file with the overrides the study put on
it, and the resolved config of every headline point.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import jinja2
import pandas

from blursim import dataset, headline, noise_bias, plots, regime
from blursim.atomic import write_atomically, write_text_atomically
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
    scenes: pandas.DataFrame = field(default_factory=pandas.DataFrame)
    noise: pandas.DataFrame = field(default_factory=pandas.DataFrame)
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
            out.append(
                (
                    f"study file ({ds.meta.get('file', '')})",
                    "study.yaml",
                    study_copy.read_text(encoding="utf-8"),
                )
            )
        for part in ds.meta.get("parts", []):
            copy = root / "parts" / part["name"] / "sweep.yaml"
            sets = part.get("overrides") or {}
            over = " — with " + ", ".join(f"{k}={v}" for k, v in sets.items()) if sets else ""
            if part["name"] != "headline" and copy.is_file():
                out.append(
                    (
                        f"part `{part['name']}`: {part['source']}{over}",
                        _rel(copy, root),
                        copy.read_text(encoding="utf-8"),
                    )
                )
            elif part["name"] == "headline" and sets:
                out.append(
                    (
                        "part `headline` overrides",
                        "study.json",
                        "\n".join(f"{k}: {v}" for k, v in sets.items()) + "\n",
                    )
                )
    else:
        copy = root / "sweep.yaml"
        if copy.is_file():
            out.append(("sweep file", "sweep.yaml", copy.read_text(encoding="utf-8")))
    rows = (
        ds.frame[ds.frame["part"] == "headline"]
        if "part" in ds.frame.columns and ds.kind == "study"
        else ds.unique()
    )
    for _, r in rows.drop_duplicates("point.hash").iterrows():
        path = ds.point_dir(r) / dataset.RESOLVED
        if path.is_file():
            title = f"resolved config: {r['scene']}, {r['point.label']} (point {r['point.hash']})"
            out.append((title, _rel(path, root), path.read_text(encoding="utf-8")))
    return out


def _provenance(ds: Dataset) -> list[str]:
    f = ds.frame
    lines = []
    for col, name in (
        ("provenance.blursim_version", "blursim version"),
        ("provenance.git_revision", "git revision"),
    ):
        if col in f.columns:
            values = sorted({str(v) for v in f[col].dropna()})
            lines.append(f"{name}: {', '.join(values)}")
    lines.append(
        f"points: {f['point.hash'].nunique()} distinct, in {len(f)} rows"
        + (f" over the parts {', '.join(dict.fromkeys(f['part']))}" if "part" in f.columns else "")
    )
    if {"config.frame.width", "config.frame.height", "frame.spp"} <= set(f.columns):
        sizes = dict.fromkeys(
            f"{'scene size' if not w else f'{int(w)}x{int(h)}'}, {int(s)} spp"
            for w, h, s in zip(
                f["config.frame.width"], f["config.frame.height"], f["frame.spp"], strict=True
            )
        )
        lines.append(f"frame: {'; '.join(sizes)}")
    meta = ds.meta
    if meta.get("variant"):
        lines.append(f"variant: {meta['variant']}")
    if meta.get("sets"):
        lines.append(
            "overrides for every point: " + ", ".join(f"{k}={v}" for k, v in meta["sets"].items())
        )
    if meta.get("seconds") is not None:
        lines.append(
            f"study wall time up to the table: {meta['seconds']:.0f} s (the points' "
            f"simulator wall times add up to {meta.get('points_seconds', 0):.0f} s)"
        )
    return lines


def _markdown(rep: Report) -> str:
    ds, h = rep.dataset, rep.headline
    title = f"{ds.title}: report"
    out = [f"# {title}", ""]
    if ds.meta.get("description"):
        out += [ds.meta["description"], ""]
    out += [f"- {line}" for line in _provenance(ds)] + [""]
    if not rep.scenes.empty:
        out += [
            "## Scenes: blur regime",
            "",
            SCENES_TEXT,
            "",
            regime.markdown(rep.scenes),
            "",
            f"CSV: [{regime.SCENES_CSV}]({regime.SCENES_CSV})",
            "",
        ]
    if not h.rows.empty:
        out += [
            "## Headline table",
            "",
            headline.rows_markdown(h),
            "",
            "CSV: [headline.csv](headline.csv)",
            "",
        ]
        if not h.ratios.empty:
            out += [
                "### Ratios",
                "",
                headline.ratios_markdown(h),
                "",
                "CSV: [headline_ratios.csv](headline_ratios.csv)",
                "",
            ]
        if h.notes:
            out += [*(f"- {n}" for n in h.notes), ""]
    if not rep.noise.empty:
        out += [
            "## Noise and bias",
            "",
            NOISE_TEXT,
            "",
            noise_bias.markdown(rep.noise),
            "",
            f"CSV: [{noise_bias.NOISE_CSV}]({noise_bias.NOISE_CSV})",
            "",
        ]
    out += ["## Figures", ""]
    for fig in rep.figures:
        out += [f"### {fig.title}", ""]
        out += [fig.description, ""]
        if fig.skipped:
            out += [f"*Skipped: {fig.skipped}.*", ""]
            continue
        links = _figure_links(fig, rep.folder)
        files = f"Files: [PNG]({links['png']}), [PDF]({links['pdf']}), [data (CSV)]({links['csv']})"
        out += [f"![{fig.title}]({links['png']})", "", files, ""]
        out += [f"- {n}" for n in fig.notes] + ([""] if fig.notes else [])
    out += ["## Configs used", ""]
    for name, shown, text in _configs(ds):
        out += [
            f"### {name}",
            "",
            f"[{shown}]({shown})",
            "",
            "```yaml",
            text.rstrip("\n"),
            "```",
            "",
        ]
    when = datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC")
    out += [f"*Written {when} by `python -m blursim report`.*", ""]
    return "\n".join(out)


SCENES_TEXT = (
    "Per triangle of each scene's first frame at the size it is rendered at (`frame.blur.*`, "
    "MODEL.md §8.1): the median and 90th percentile of its vertices' mean screen motion over "
    "the shutter and of its circle-of-confusion radius, the area-weighted medians (the motion "
    "and CoC of a typical drawn pixel) and its screen area."
)


NOISE_TEXT = (
    "Each configuration run with several seeds, against the mean of its references (MODEL.md "
    "§11.1): noise is the RMS over pixels of the standard deviation over seeds, bias the RMS "
    "of the seeds' mean image against the reference with the two means' own noise taken out, "
    "and the error the RMS over seeds of each image's error (its square is bias² + noise² + "
    "the reference's noise²/references)."
)


def _figure_links(fig: plots.PlotResult, folder: Path) -> dict[str, str]:
    """A drawn figure's files by suffix (png, pdf, csv), relative to the report's folder."""
    return {p.suffix[1:]: _rel(p, folder) for p in fig.files}


def _html_table(table: pandas.DataFrame) -> str:
    """A formatted headline table (its cells are text, escaped here) as HTML; the template's
    CSS right-aligns the number columns."""
    return table.to_html(index=False, border=0, classes="numbers")


def _html(rep: Report) -> str:
    ds, h = rep.dataset, rep.headline
    env = jinja2.Environment(
        loader=jinja2.PackageLoader("blursim", "templates"),
        autoescape=True,
        trim_blocks=True,
        lstrip_blocks=True,
        undefined=jinja2.StrictUndefined,
    )
    return env.get_template(REPORT_HTML).render(
        title=f"{ds.title}: report",
        description=ds.meta.get("description"),
        provenance=_provenance(ds),
        scenes=_html_table(regime.formatted(rep.scenes)) if not rep.scenes.empty else None,
        scenes_text=SCENES_TEXT,
        scenes_csv=regime.SCENES_CSV,
        noise=_html_table(noise_bias.formatted(rep.noise)) if not rep.noise.empty else None,
        noise_text=NOISE_TEXT,
        noise_csv=noise_bias.NOISE_CSV,
        headline=_html_table(headline.rows_table(h)) if not h.rows.empty else None,
        ratios=_html_table(headline.ratios_table(h)) if not h.ratios.empty else None,
        notes=h.notes,
        name_columns=headline.NAME_COLUMNS,
        figures=[(fig, _figure_links(fig, rep.folder)) for fig in rep.figures],
        configs=_configs(ds),
        written=datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC"),
    )


def build(
    folder: PathLike, *, ds: Dataset | None = None, jobs: int | None = None, **load_kw: Any
) -> Report:
    """Figures (drawn on up to ``jobs`` processes, None: one per core), headline table and
    report files of a study (or sweep) folder."""
    ds = ds if ds is not None else dataset.load(folder, **load_kw)
    root = ds.root
    figures = plots.make_all(ds, root / FIGURES_DIR, jobs=jobs)
    h = headline.build(ds)
    images = next((f.figure for f in figures if f.kind == "images" and f.figure), None)
    files: list[Path] = []
    if not h.rows.empty:
        files += headline.write(
            h, root, ds.title, _rel(images, root) if images is not None else None
        )
    scenes = regime.table(ds)
    if not scenes.empty:
        files.append(regime.write(scenes, root))
    noise = noise_bias.table(ds)
    if not noise.empty:
        path = root / noise_bias.NOISE_CSV
        write_atomically(path, lambda tmp: noise.to_csv(tmp, index=False))
        files.append(path)
    rep = Report(root, ds, h, scenes, noise, figures)
    write_text_atomically(root / REPORT_MD, _markdown(rep))
    write_text_atomically(root / REPORT_HTML, _html(rep))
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
        lines.append(
            f"  headline: {headline.HEADLINE_CSV}, {headline.RATIOS_CSV}, {headline.HEADLINE_MD}"
        )
    return "\n".join(lines)
