"""The pages of the documentation that come from the project's data, written as
reStructuredText into ``docs/_auto/`` before Sphinx reads its sources (``conf.py``
calls :func:`write_all`).

Nothing here names a model: the API pages cover every module of ``generated/`` and
every module of ``studies/`` with an ``__all__``; the model pages cover every model
of ``generated/manifest.json`` (its network from the model file through
``derive.loader``, its parameters from the generated module, its formulas from the
LaTeX fragments the manifest lists); the reproduction and errata pages come from
``results/reproduction.json``.  A model, a generated module or a studies module
added to the project appears without an edit here.
"""
from __future__ import annotations

import dataclasses
import importlib
import json
import pkgutil
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
AUTO = Path(__file__).resolve().parent / "_auto"
MANIFEST = ROOT / "generated" / "manifest.json"
REPRODUCTION = ROOT / "results" / "reproduction.json"


# --- reStructuredText helpers -------------------------------------------------

def heading(text: str, mark: str = "=") -> list[str]:
    return [text, mark * len(text), ""]


def cell(value) -> str:
    """A table cell: one line, no markup of its own."""
    text = " ".join(str(value).split())
    text = text.replace("\\", "\\\\").replace("*", "\\*").replace("`", "\\`").replace("|", "\\|")
    text = re.sub(r"(\w)_(?=\W|$)", r"\1\\_", text)  # ``word_`` would be a reference
    return text or " "


def list_table(header: list[str], rows: list[list], widths: list[int] | None = None, title: str = "") -> list[str]:
    lines = [f".. list-table:: {title}".rstrip(), "   :header-rows: 1"]
    if widths:
        lines.append("   :widths: " + " ".join(str(w) for w in widths))
    lines.append("")
    for row in [header] + rows:
        lines.append(f"   * - {cell(row[0])}")
        lines += [f"     - {cell(x)}" for x in row[1:]]
    return lines + [""]


def literal(text) -> str:
    return f"``{text}``" if str(text) else ""


def write(path: Path, lines: list[str]) -> None:
    """Write only when the text changed, so that Sphinx's incremental build holds."""
    text = "\n".join(lines).rstrip() + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.is_file() or path.read_text() != text:
        path.write_text(text)


# --- API reference -----------------------------------------------------------

def package_modules(package: str) -> list[str]:
    pkg = importlib.import_module(package)
    return sorted(f"{package}.{m.name}" for m in pkgutil.iter_modules(pkg.__path__)
                  if not m.name.startswith("_") and not m.ispkg)


def public_studies_modules() -> list[str]:
    """The modules of ``studies/`` that declare a public API (an ``__all__``)."""
    out = []
    for name in package_modules("studies"):
        if hasattr(importlib.import_module(name), "__all__"):
            out.append(name)
    return out


def api_page(module: str) -> list[str]:
    return heading(f"``{module}``") + [
        f".. automodule:: {module}",
        "   :members:",
        "",
    ]


def write_api() -> None:
    generated, studies = package_modules("generated"), public_studies_modules()
    for module in generated + studies + ["derive.vocabulary", "derive.responses"]:
        write(AUTO / "api" / f"{module}.rst", api_page(module))
    lines = heading("API reference") + [
        "Every module of ``generated/`` (the evaluators ``make derive`` writes; NumPy only),",
        "the model-file vocabulary ``derive.vocabulary`` (its responses and weightings in ``derive.responses``), and every module of ``studies/``",
        "that declares a public API (``__all__``).", "",
    ]
    for title, modules in (("Generated evaluators", generated), ("Model files", ["derive.vocabulary", "derive.responses"]),
                           ("Studies", studies)):
        lines += heading(title, "-") + [".. toctree::", "   :maxdepth: 1", ""]
        lines += [f"   {module}" for module in modules] + [""]
    write(AUTO / "api" / "index.rst", lines)


# --- model pages ---------------------------------------------------------------

FORMULA = re.compile(r"^% formula: (\S+)\n(.*?)^% end formula", re.S | re.M)


def formula_math(body: str) -> str | None:
    """The displayed math of one LaTeX formula block: an ``align*`` environment as it
    is, or a table row ``$lhs$ & $rhs$ \\\\`` as ``lhs = rhs``."""
    body = body.strip()
    found = re.search(r"\\begin\{align\*\}.*?\\end\{align\*\}", body, re.S)
    if found:
        return found.group(0)
    row = re.match(r"^\$(.*?)\$\s*&\s*\$(.*)\$\s*\\\\(\[[^\]]*\])?\s*$", body, re.S)
    if row:
        lhs, rhs = row.group(1).strip(), row.group(2).strip()
        return r"\begin{align*}" + f"\n{lhs} &= {rhs}\n" + r"\end{align*}"
    return None


def formulas(tex: Path) -> list[tuple[str, str]]:
    """``(id, math)`` of every formula block of a LaTeX fragment."""
    out = []
    for found in FORMULA.finditer(tex.read_text()):
        math = formula_math(found.group(2))
        if math is not None:
            out.append((found.group(1), math))
    return out


def _words(value) -> str:
    if value is None:
        return ""
    name = getattr(value, "name", None)
    if isinstance(name, str) and hasattr(value, "kind"):  # a Parameter
        return name
    return str(value)


def element_rows(model) -> list[list[str]]:
    """Name, kind, points and values of every element, through the vocabulary's own
    ``element_points`` / ``element_values`` where they know the kind, else from the
    element's fields (strings are points, the rest values)."""
    from derive import vocabulary as V

    kinds = {cls: kind for kind, cls in getattr(V, "ELEMENT_KINDS", {}).items()}
    rows = []
    for e in model.elements:
        try:
            points = [str(p) for p in V.element_points(e)]
            values = [_words(v) for v in V.element_values(e)]
        except Exception:  # an element kind the helpers do not know: read its fields
            points, values = [], []
            for f in dataclasses.fields(e):
                if f.name == "name":
                    continue
                v = getattr(e, f.name)
                if isinstance(v, str) or (isinstance(v, tuple) and all(isinstance(x, str) for x in v)):
                    points += [v] if isinstance(v, str) else list(v)
                else:
                    values.append(f"{f.name} = {_words(v)}")
        rows.append([e.name or "", kinds.get(type(e), type(e).__name__), ", ".join(points), ", ".join(values)])
    return rows


def body_rows(model) -> list[list[str]]:
    rows = []
    for name, body in model.bodies.items():
        fields = {f.name: getattr(body, f.name) for f in dataclasses.fields(body)} if dataclasses.is_dataclass(body) else {}
        values = [f"{k} = {_words(v)}" for k, v in fields.items()
                  if k not in ("description", "points") and v is not None]
        points = fields.get("points") or {}
        if points:
            values.append("points: " + "; ".join(f"{p} at {tuple(_words(c) for c in xy)}" for p, xy in points.items()))
        rows.append([name, type(body).__name__, ", ".join(values), fields.get("description", "")])
    return rows


def parameter_rows(model, module) -> list[list[str]]:
    nominal, ranges = getattr(module, "NOMINAL", {}), getattr(module, "RANGES", {})
    rows = []
    for p in model.parameters:
        low, high = ranges.get(p.name, (p.low, p.high))
        rows.append([p.name, p.description or p.name, p.unit, nominal.get(p.name, p.nominal),
                     "" if low is None else f"{low:g} to {high:g}"])
    return rows


def response_rows(model, module) -> list[list[str]]:
    units = getattr(module, "UNITS", {})
    weighted = getattr(module, "WEIGHTED", {})
    infinite = getattr(module, "INFINITE", {})
    rows = []
    for name, r in model.responses.items():
        base, weighting = weighted.get(name, (None, None))
        extra = f"weighted: {base} through {weighting}" if weighting else ""
        if name in infinite:
            extra = (extra + "; " if extra else "") + "infinite: " + infinite[name]
        rows.append([name, r.description or type(r).__name__.lower(), units.get(name, ""), extra])
    return rows


def model_page(name: str, entry: dict, formula_sources: dict) -> list[str]:
    from derive import loader

    model = loader.load(ROOT / entry["file"])
    module = importlib.import_module(f"generated.{name}")
    lines = heading(entry["title"]) + [
        f"Model file ``{entry['file']}``; evaluators :mod:`generated.{name}` "
        f"(closed forms: {entry.get('closed_forms', '')}).", "",
    ]
    for paragraph in (model.description or "").split("\n\n"):
        if paragraph.strip():
            lines += [" ".join(paragraph.split()), ""]
    lines += heading("Network", "-")
    lines += list_table(["body", "kind", "values", "description"], body_rows(model), [15, 12, 45, 28], "Bodies")
    roads = ", ".join(str(r) for r in model.roads)
    lines += [f"Road inputs: {roads} (velocity white noise, two-sided density ``S0``, independent).", ""]
    lines += list_table(["element", "kind", "points", "values"], element_rows(model), [30, 14, 26, 30], "Elements")
    lines += heading("Parameters", "-")
    lines += list_table(["name", "description", "unit", "nominal", "realistic range"], parameter_rows(model, module),
                        [10, 44, 10, 14, 22])
    lines += heading("Responses", "-")
    lines += list_table(["name", "description", "unit", "notes"], response_rows(model, module), [24, 40, 10, 26])
    sections = entry.get("sections") or [[Path(o).stem.replace("_", " "), Path(o).stem]
                                          for o in entry.get("outputs", {}) if o.startswith("latex/")]
    if sections:
        lines += heading("Formulas", "-") + [
            "As derived, verified and written by ``make derive`` into ``generated/latex/`` (the",
            "fragments to paste); each formula is labelled with its identifier, its thesis source",
            "and its verification in ``generated/manifest.json``.", "",
        ]
    for title, stem in sections:
        tex = ROOT / "generated" / "latex" / f"{stem}.tex"
        if not tex.is_file():
            continue
        lines += heading(title[0].upper() + title[1:], "~") + [f"From ``generated/latex/{stem}.tex``.", ""]
        for fid, math in formulas(tex):
            source = formula_sources.get(fid) or formula_sources.get(fid.rsplit(".", 1)[0], "")
            lines += [f"``{fid}``" + (f" ({cell(source)})" if source else ""), "", ".. math::", "   :nowrap:", ""]
            lines += [f"   {line}" for line in math.splitlines()] + [""]
    return lines


def write_models() -> None:
    manifest = json.loads(MANIFEST.read_text())
    sources = {f["name"]: f.get("source", "") for f in manifest.get("formulas", [])}
    names = sorted(manifest["models"])
    for name in names:
        write(AUTO / "models" / f"{name}.rst", model_page(name, manifest["models"][name], sources))
    write(AUTO / "models" / "index.rst", heading("Models") + [
        "One page per model of ``generated/manifest.json``: its network, its parameters",
        "with units and realistic ranges, its responses and its formulas.", "",
        ".. toctree::", "   :maxdepth: 1", "",
    ] + [f"   {name}" for name in names])


# --- reproduction table and errata ---------------------------------------------

def _value(record: dict, key: str) -> str:
    value = record.get(key)
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def _thesis(record: dict) -> str:
    if record.get("printed") is not None:
        return _value(record, "printed")
    criterion = record.get("criterion") or ""
    return criterion.replace("engine ", "") if criterion else _value(record, "thesis")


def write_reproduction() -> None:
    from studies import reproduction as R

    rows = json.loads(REPRODUCTION.read_text())
    n = R.counts(rows)
    statuses = [s for s in ("agrees", "approximate", "differs", "not-checkable")]
    lines = heading("Reproduction of the thesis's claims") + [
        "Every checkable statement of the thesis, as ``make reproduce`` records it in",
        "``results/reproduction.json`` (its fields are described in the README); the tests",
        "recompute each engine value by an independent path (the *check* of each record).",
        "The errata are on their own page, :doc:`errata`.", "",
        f"{n['total']} records: " + ", ".join(f"{n.get(s, 0)} {s}" for s in statuses) + ".", "",
    ]
    lines += list_table(["chapter"] + statuses,
                        [[R.CHAPTER_TITLES.get(c, c)] + [k.get(s, 0) for s in statuses] for c, k in n["chapters"].items()],
                        title="Records by chapter and status")
    for c in R.CHAPTERS:
        here = [r for r in rows if R.chapter(r["section"]) == c]
        if not here:
            continue
        lines += heading(R.CHAPTER_TITLES.get(c, c), "-")
        lines += list_table(["id", "location", "claim (the thesis's words)", "quantity", "thesis", "engine", "status"],
                            [[r["id"], r.get("location", ""), r.get("claim", ""), r.get("quantity", ""), _thesis(r),
                              (_value(r, "engine") + ("" if r.get("unit") in (None, "", "1") else " " + r["unit"])),
                              r["status"]] for r in here],
                            [12, 10, 28, 22, 8, 10, 10])
    write(AUTO / "reproduction.rst", lines)

    errata = [r for r in rows if r["status"] == "differs"]
    lines = heading("Errata") + [
        f"The {len(errata)} records of :doc:`reproduction` whose evidence contradicts the thesis",
        "(status ``differs``): the claim in the thesis's words, what the engine measures, why the",
        "engine is right, and the second, independent check.", "",
    ]
    for r in errata:
        lines += heading(f"{r['id']} ({r.get('location', '')})", "-")
        lines += [f"   {cell(r.get('claim', ''))}", "",
                  f"* measured: {cell(r.get('quantity', ''))} = **{cell(_value(r, 'engine'))}**"
                  f" (thesis: {cell(_thesis(r))})",
                  f"* evidence: {cell(r.get('note', ''))}",
                  f"* second check: {cell(r.get('check', ''))}", ""]
    slips = getattr(R, "TEXT_SLIPS", [])
    if slips:
        lines += heading("Slips of wording, labels and references (not errata)", "-")
        lines += [f"* **{cell(where)}**: {cell(text)}" for where, text in slips] + [""]
    write(AUTO / "errata.rst", lines)


def write_all() -> None:
    write_api()
    write_models()
    write_reproduction()
