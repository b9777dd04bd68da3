#!/usr/bin/env python3
"""The Python module's contract (run by ctest with PYTHONPATH=build/python): the same numbers as
the command, DataFrames with the JSON's columns, errors as ValueError, the GIL released."""
import json
import math
import subprocess
import sys
import tempfile
import threading
import time
import unittest
from pathlib import Path

HYPAN = sys.argv[1]
SOURCE = Path(sys.argv[2])
import hypan  # noqa: E402  (PYTHONPATH from ctest)

SMALL = ('[body]\nkind = "ogive-cylinder"\nnose_length = 2\ndiameter = 1\ncylinder_length = 2\n'
         'axial_panels = 16\ncircumferential_panels = 12\nsymmetry = "half"\n'
         '[flow]\nmach = [2, 6]\nalpha_deg = [0, 3]\nk = [0, 0.1]\n[motion]\nrigid = ["pitch", "plunge"]\n')


def command_json(*args):
    p = subprocess.run([HYPAN, *args, "--json"], capture_output=True, text=True, timeout=300)
    assert p.returncode in (0, 4), p.stderr
    return json.loads(p.stdout)


class PythonModule(unittest.TestCase):
    def test_version_is_the_commands(self):
        p = subprocess.run([HYPAN, "--version"], capture_output=True, text=True)
        self.assertEqual(p.stdout.split()[1], hypan.__version__)
        self.assertIn(hypan.__git_revision__, p.stdout)

    def test_cone_returns_the_commands_keys_and_numbers(self):
        for kw, args in [({"mach": 6, "half_angle_deg": 10}, ["--mach", "6", "--half-angle", "10"]),
                         ({"mach": 2.5, "half_angle_deg": 15, "gamma": 1.3, "pivot": 0.6},
                          ["--mach", "2.5", "--half-angle", "15", "--gamma", "1.3", "--pivot", "0.6"])]:
            self.assertEqual(hypan.cone(**kw), command_json("cone", *args))
        with self.assertRaises(ValueError) as e:
            hypan.cone(mach=0.5, half_angle_deg=10)
        self.assertIn("Mach", str(e.exception))

    def test_run_gives_the_commands_numbers_as_dataframes(self):
        with tempfile.TemporaryDirectory() as d:
            job = Path(d) / "job.toml"
            job.write_text(SMALL)
            ref = command_json("run", str(job))
            for source in (str(job), job, SMALL):  # a path, a PathLike, the text itself
                r = hypan.run(source)
                self.assertEqual(len(r.cases), len(ref["cases"]))
                self.assertEqual(len(r.derivatives), len(ref["derivatives"]))
                for key in ("mach", "alpha_deg", "k", "CN", "CA", "Cm", "xcp", "status"):
                    self.assertEqual(r.cases[key].tolist(), [c[key] for c in ref["cases"]], key)
                for key in ("CN_alpha", "Cm_alpha", "Cmq_plus_Cmalphadot"):
                    got = r.derivatives[key].tolist()
                    want = [d[key] for d in ref["derivatives"]]
                    self.assertEqual([None if x != x else x for x in got], want, key)
                self.assertIn("method.influence_mach", r.derivatives.columns)
                # harmonic rows: one per case with k > 0 and motion; the GAF 2 x 2 per such case
                harmonic = [c for c in ref["cases"] if c.get("motions")]
                self.assertEqual(len(r.motions), 2 * len(harmonic))
                self.assertEqual(len(r.gaf), 4 * len(harmonic))
                first = harmonic[0]
                row = r.motions[(r.motions.motion == "pitch")].iloc[0]
                self.assertEqual(row["Cm_im"], first["motions"]["pitch"]["Cm"]["im"])

    def test_run_with_panels_gives_arrays_and_cp(self):
        r = hypan.run(SMALL.replace("k = [0, 0.1]", "k = [0]").replace('[motion]\nrigid = ["pitch", "plunge"]\n', ""),
                      panels=True)
        n = len(r.panels["area"])
        self.assertEqual(r.panels["centroid"].shape, (n, 3))
        self.assertEqual(r.panels["normal"].shape, (n, 3))
        self.assertEqual(r.cp.shape, (len(r.cases), n))
        self.assertEqual(len(r.cp_names), len(r.cases))
        # the loads are the Cp integrated: CN of the 3-deg case from the arrays (half body: twice)
        import numpy as np
        i = r.cases.index[(r.cases.mach == 2) & (r.cases.alpha_deg == 3)][0]
        fz = -2 * np.sum(r.cp[i] * r.panels["area"] * r.panels["normal"][:, 2])
        self.assertAlmostEqual(fz / r.reference["area"], r.cases.CN[i], places=10)

    def test_analysis_points_give_the_commands_numbers(self):
        # One steady model per Mach number kept for many solves: the same numbers as `hypan run`.
        ref = command_json("run", self._write(SMALL))
        a = hypan.analysis(SMALL)
        n = len(a.panels["area"])
        self.assertEqual(a.reference["area"], ref["reference"]["area"])
        for mach in (2, 6):
            p = a.at(mach)
            rows = [d for d in ref["derivatives"] if d["mach"] == mach]
            self.assertAlmostEqual(p.CN_alpha, rows[0]["CN_alpha"], places=12)
            self.assertAlmostEqual(p.xcp, rows[0]["xcp"], places=12)
            self.assertIn("steady_euler", [c[0] for c in p.choices])
            dyn = p.harmonic(0.1)
            self.assertAlmostEqual(dyn["Cmq_plus_Cmalphadot"], [d for d in rows if d["k"] == 0.1][0]["Cmq_plus_Cmalphadot"],
                                   places=12)
            s = p.solve(3.0, fields=True)
            case = [c for c in ref["cases"] if c["mach"] == mach and c["alpha_deg"] == 3 and c["k"] == 0][0]
            for key in ("CN", "CA", "Cm", "CL", "CD"):
                self.assertAlmostEqual(s[key], case[key], places=12, msg=key)  # to round-off
            self.assertEqual(s["cp"].shape, (n,))
            self.assertEqual(s["velocity"].shape, (n, 3))
            forebody = [i for i, c in enumerate(a.panels["component"]) if c != "base"]
            self.assertAlmostEqual(2 * s["force"][forebody, 2].sum(), case["CN"], places=10)  # half body: twice
        with self.assertRaises(ValueError):
            a.at(0.8)
        with self.assertRaises(ValueError):
            a.at(2).solve(3.0, beta_deg=1.0)  # a half body needs beta = 0

    def test_flight_condition_gives_the_commands_friction(self):
        # A Reynolds number in the job: the same CA split as `hypan run`, and the wall shear per panel.
        job = SMALL.replace("k = [0, 0.1]\n[motion]\nrigid = [\"pitch\", \"plunge\"]\n", "reynolds_number = 1e7\n")
        ref = command_json("run", self._write(job))
        s = hypan.analysis(job).at(6).solve(3.0, fields=True)
        case = [c for c in ref["cases"] if c["mach"] == 6 and c["alpha_deg"] == 3][0]
        for key in ("CA", "CA_pressure", "CA_friction", "CA_base", "CN", "Cm", "CN_crossflow", "Cm_crossflow"):
            self.assertAlmostEqual(s[key], case[key], places=12, msg=key)
        self.assertGreater(s["CA_friction"], 0)
        self.assertGreater(s["CN_crossflow"], 0)  # at 3 deg, with the flight condition's default
        self.assertGreater(s["tau_wall"].max(), 0)

    def _write(self, text):
        f = tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False)
        f.write(text)
        f.close()
        return f.name

    def test_bad_jobs_raise_value_error_with_the_line(self):
        with self.assertRaises(ValueError) as e:
            hypan.run(SMALL.replace("axial_panels = 16", "axial_panels = true"))
        self.assertIn("<text>:6:", str(e.exception))
        with self.assertRaises(ValueError):
            hypan.run("missing-job.toml")

    def test_the_gil_is_released_while_hypan_computes(self):
        ticks = []
        stop = threading.Event()

        def count():
            while not stop.is_set():
                ticks.append(1)
                time.sleep(0.001)
        t = threading.Thread(target=count)
        t.start()
        start = len(ticks)
        hypan.run(SMALL.replace("axial_panels = 16", "axial_panels = 40").replace("circumferential_panels = 12",
                                                                                  "circumferential_panels = 24"))
        stop.set()
        t.join()
        self.assertGreater(len(ticks) - start, 5, "the counting thread never ran while hypan computed")


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
