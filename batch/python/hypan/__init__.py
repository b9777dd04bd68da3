"""hypan from Python: the same cone theory and job runs as the command, with the same numbers.

    import hypan                          # PYTHONPATH=build/python
    hypan.__version__                     # as `hypan --version`
    hypan.cone(mach=6, half_angle_deg=10)  # the keys of `hypan cone --json`
    r = hypan.run("jobs/default.toml")    # a job file, or the TOML text of one
    r.cases, r.derivatives                # pandas DataFrames with the JSON's columns
    r.motions, r.gaf                      # harmonic jobs: one row per case and motion / mode pair
    r = hypan.run(text, panels=True)      # r.panels (centroid, normal, area, component), r.cp
    p = hypan.analysis(text).at(3.0)      # one steady model kept: p.CN_alpha, p.solve(2.0)["cp"]

Bad input raises ValueError with the command's message (file, line and key). Failed cases are rows
with status "failed", their message, and None/NaN for every number, as in the JSON.
"""
import json
import os
from dataclasses import dataclass, field
from typing import Optional

import pandas as pd

from . import _hypan

__version__ = _hypan.__version__
__git_revision__ = _hypan.__git_revision__
JobError = _hypan.JobError
InputError = _hypan.InputError


def cone(mach, half_angle_deg, gamma=1.4, pivot=None):
    """Exact inviscid sharp-cone theory and its linear counterpart, as `hypan cone --json`
    (pivot: the moment reference x/l from the apex, 0 when None)."""
    return json.loads(_hypan.cone_json(float(mach), float(half_angle_deg), float(gamma),
                                       0.0 if pivot is None else float(pivot)))


@dataclass
class Result:
    """One job's results: DataFrames with the columns of `hypan run --json`."""
    cases: pd.DataFrame
    derivatives: pd.DataFrame
    motions: pd.DataFrame
    gaf: pd.DataFrame
    reference: dict
    warnings: list
    json: dict = field(repr=False)
    panels: Optional[dict] = field(default=None, repr=False)
    cp: Optional[object] = field(default=None, repr=False)  # numpy (cases, panels) with panels=True
    cp_names: Optional[list] = field(default=None, repr=False)


_CASE_KEYS = ("mach", "alpha_deg", "beta_deg", "k")


def _motions(cases):
    rows = []
    for c in cases:
        for name, loads in (c.get("motions") or {}).items():
            row = {k: c[k] for k in _CASE_KEYS}
            row["motion"] = name
            for q, v in loads.items():
                row[f"{q}_re"], row[f"{q}_im"] = v["re"], v["im"]
            rows.append(row)
    return pd.DataFrame(rows)


def _gaf(cases):
    rows = []
    for c in cases:
        g = c.get("gaf")
        if not g:
            continue
        for i, mi in enumerate(g["modes"]):
            for j, mj in enumerate(g["modes"]):
                rows.append({**{k: c[k] for k in _CASE_KEYS}, "mode_i": mi, "mode_j": mj,
                             "re": g["re"][i][j], "im": g["im"][i][j]})
    return pd.DataFrame(rows)


def _job_text(job):
    """(text, source) of a job given as a path to a .toml file or as its text."""
    text, source = job, "<text>"
    if isinstance(job, os.PathLike) or (isinstance(job, str) and "\n" not in job and job.endswith(".toml")):
        source = os.fspath(job)
        if not os.path.isfile(source):
            raise ValueError(f"{source}: job file not found")
        with open(source, encoding="utf-8") as f:
            text = f.read()
    return text, source


def analysis(job):
    """The engine's analysis of a job's body (its [body], [reference], [method] and [motion]; the
    job is checked as for run, but of [flow] only γ is used): a = hypan.analysis(job); p = a.at(mach) assembles and factors the steady
    model once; p.CN_alpha, p.Cm_alpha, p.xcp, p.choices; p.solve(alpha_deg, beta_deg=0,
    fields=False) gives the loads and numpy panel arrays (cp; with fields velocity, force,
    mach_local, source, cp_<rule>); p.harmonic(k) the pitch-and-plunge derivatives (per q L/V).
    a.panels and a.reference as run(..., panels=True) and the JSON's reference. The GIL is
    released while it computes."""
    return _hypan.Analysis(*_job_text(job))


def run(job, panels=False):
    """Runs a job (a path to a .toml file, or its text) like `hypan run --json`."""
    text, source = _job_text(job)
    out = _hypan.run_job(text, source, bool(panels))
    j = json.loads(out["json"])
    flat = [{k: v for k, v in c.items() if k not in ("motions", "gaf")} for c in j["cases"]]
    return Result(cases=pd.json_normalize(flat), derivatives=pd.json_normalize(j["derivatives"]),
                  motions=_motions(j["cases"]), gaf=_gaf(j["cases"]), reference=j["reference"],
                  warnings=j.get("warnings", []), json=j, panels=out.get("panels"), cp=out.get("cp"),
                  cp_names=out.get("cp_names"))
