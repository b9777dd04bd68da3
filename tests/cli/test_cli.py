#!/usr/bin/env python3
"""The command-line contract of `hypan`, exercised as a user would (run by ctest)."""
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET
from pathlib import Path

HYPAN = sys.argv[1]
SOURCE = Path(sys.argv[2])


def run(*args, timeout=120):
    return subprocess.run([HYPAN, *args], capture_output=True, text=True, timeout=timeout)


# The example jobs are real missile cases (the default job: 8 Mach numbers with the harmonic k -> 0
# problem, about 20 s in Release); under the sanitizers they run several times slower.
EXAMPLE_JOB_TIMEOUT = 900
# Under the sanitizers (scripts/test --sanitize sets ASAN_OPTIONS) each run costs several times
# more: the fuzzers then try a third of their mutations (the same seeds, the first ones).
SANITIZED = "ASAN_OPTIONS" in os.environ
def fuzz_trials(n):
    return max(10, n // 3) if SANITIZED else n


def cone_tri(half_angle_deg, length, rings, around, closed=True, flip=None):
    """A Cart3D .tri cone: apex at the origin, rings equally spaced in x, a base fan when closed;
    triangle `flip` wound the wrong way."""
    tan = math.tan(math.radians(half_angle_deg))
    verts = [(0.0, 0.0, 0.0)]
    for i in range(1, rings + 1):
        x = length * i / rings
        verts += [(x, x * tan * math.cos(2 * math.pi * j / around), x * tan * math.sin(2 * math.pi * j / around))
                  for j in range(around)]
    ring = lambda i, j: 1 + (i - 1) * around + j % around
    tris = [(0, ring(1, j + 1), ring(1, j)) for j in range(around)]
    for i in range(1, rings):
        for j in range(around):
            tris += [(ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)), (ring(i, j), ring(i + 1, j + 1), ring(i + 1, j))]
    if closed:
        verts.append((length, 0.0, 0.0))
        tris += [(len(verts) - 1, ring(rings, j), ring(rings, j + 1)) for j in range(around)]
    if flip is not None:
        tris[flip] = (tris[flip][0], tris[flip][2], tris[flip][1])
    return (f"{len(verts)} {len(tris)}\n" + "".join(f"{x} {y} {z}\n" for x, y, z in verts) +
            "".join(f"{a + 1} {b + 1} {c + 1}\n" for a, b, c in tris))


def merged_tri(*parts):
    """One Cart3D .tri of several (.tri text, x shift) parts: each part's vertices and triangles in turn."""
    verts, tris = [], []
    for text, shift in parts:
        lines = text.split("\n")
        nv, nt = map(int, lines[0].split())
        offset = len(verts)
        verts += [tuple(float(c) + (shift if k == 0 else 0.0) for k, c in enumerate(l.split())) for l in lines[1:1 + nv]]
        tris += [tuple(int(c) + offset for c in l.split()) for l in lines[1 + nv:1 + nv + nt]]
    return (f"{len(verts)} {len(tris)}\n" + "".join(f"{x} {y} {z}\n" for x, y, z in verts) +
            "".join(f"{a} {b} {c}\n" for a, b, c in tris))


class Cli(unittest.TestCase):
    def test_version(self):
        p = run("--version")
        self.assertEqual(p.returncode, 0)
        self.assertRegex(p.stdout, r"^hypan \d+\.\d+\.\d+ \(git \S+\)")

    def test_cone_json_keys(self):
        p = run("cone", "--mach", "2", "--half-angle", "10", "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        for k in ["mach", "half_angle_deg", "gamma", "shock_angle_deg", "surface_mach", "pc_over_pinf",
                  "cp", "cn_alpha", "cm_alpha", "xcp_over_length", "cn_q", "cm_q", "cn_alphadot",
                  "cm_alphadot", "cnq_plus_cnalphadot", "cmq_plus_cmalphadot"]:
            self.assertIn(k, j)
        self.assertAlmostEqual(j["shock_angle_deg"], 31.2061, places=3)
        self.assertTrue(all(isinstance(v, (int, float)) for k, v in j.items()
                            if k not in ("linear_potential", "slender_body", "warnings")))
        self.assertEqual(j["warnings"], [])

    def test_cone_pivot_moves_the_moment(self):
        a = json.loads(run("cone", "--mach", "3", "--half-angle", "10", "--json").stdout)
        b = json.loads(run("cone", "--mach", "3", "--half-angle", "10", "--pivot", "0.6", "--json").stdout)
        self.assertAlmostEqual(b["cm_alpha"], a["cm_alpha"] + 0.6 * a["cn_alpha"], places=12)
        self.assertAlmostEqual(b["cn_q"], a["cn_q"] - 0.6 * a["cn_alpha"], places=12)
        self.assertAlmostEqual(b["cn_alphadot"], a["cn_alphadot"], places=12)

    def test_near_detachment_warns(self):
        j = json.loads(run("cone", "--mach", "1.5", "--half-angle", "30", "--json").stdout)
        self.assertTrue(any("surface Mach" in w for w in j["warnings"]))

    def test_cone_table_is_readable(self):
        p = run("cone", "--mach", "10", "--half-angle", "15")
        self.assertEqual(p.returncode, 0)
        self.assertIn("CN_alpha", p.stdout)
        self.assertIn("superinclined", p.stdout)

    def test_invalid_values_exit_2_and_name_the_option(self):
        for args, option in [(["--mach", "1", "--half-angle", "10"], "--mach"),
                             (["--mach", "2", "--half-angle", "0"], "--half-angle"),
                             (["--mach", "2", "--half-angle", "90"], "--half-angle"),
                             (["--mach", "2", "--half-angle", "10", "--gamma", "0.9"], "--gamma"),
                             (["--mach", "x", "--half-angle", "10"], "--mach"),
                             (["--half-angle", "10"], "--mach")]:
            p = run("cone", *args, "--json")
            self.assertEqual(p.returncode, 2, args)
            self.assertEqual(p.stdout, "", args)
            self.assertIn(option, p.stderr, args)

    def test_detached_exits_3_with_detachment_angle(self):
        p = run("cone", "--mach", "2", "--half-angle", "45", "--json")
        self.assertEqual(p.returncode, 3)
        self.assertEqual(p.stdout, "")
        self.assertIn("40.68", p.stderr)

    def test_default_job_json(self):
        p = run("run", str(SOURCE / "jobs" / "default.toml"), "--json", timeout=EXAMPLE_JOB_TIMEOUT)
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        self.assertGreater(len(j["cases"]), 0)
        for k in ["mach", "alpha_deg", "beta_deg", "k", "status", "message", "CN", "CA", "CY", "CL",
                  "CD", "Cm", "Cn", "Cl", "xcp"]:
            self.assertIn(k, j["cases"][0])
        for k in ["mach", "k", "CN_alpha", "Cm_alpha", "xcp"]:
            self.assertIn(k, j["derivatives"][0])

    def test_every_example_job_runs(self):
        for job in sorted((SOURCE / "jobs").glob("*.toml")):
            p = run("mesh", str(job), "--json")
            self.assertEqual(p.returncode, 0, f"{job}: {p.stderr}")
            text = job.read_text()
            if "[flow]" in text and "# tests: mesh only" not in text:
                p = run("run", str(job), timeout=EXAMPLE_JOB_TIMEOUT)
                # Every case runs, unless the job declares the failure it expects on purpose
                # ("# tests: expect failed cases: REASON"), which its failures must then name.
                expected = [line.split(":", 2)[2].strip() for line in text.splitlines()
                            if line.startswith("# tests: expect failed cases:")]
                if expected:
                    self.assertEqual(p.returncode, 4, f"{job}: declares failed cases; {p.stderr}")
                    self.assertIn(expected[0].split()[0], p.stderr, job)
                else:
                    self.assertEqual(p.returncode, 0, f"{job}: {p.stderr}")

    def test_mesh_summary_and_vtp(self):
        # the full CKEM body (the job itself panels the half, y >= 0, mirrored)
        job = self.write_job((SOURCE / "jobs" / "ckem-bent-nose.toml").read_text().replace('symmetry = "half"\n', ""))
        j = json.loads(run("mesh", str(job), "--json").stdout)
        for k in ["panels", "wetted_area", "volume", "base_area", "max_inclination_deg"]:
            self.assertIn(k, j)
        self.assertEqual(j["open_edges"], 0)
        self.assertAlmostEqual(j["base_area"], 3.14159265 * 0.875 ** 2, delta=0.01)
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "ckem.vtp"
            p = run("mesh", str(job), "-o", str(out))
            self.assertEqual(p.returncode, 0, p.stderr)
            root = ET.parse(out).getroot()
            piece = root.find("PolyData/Piece")
            self.assertEqual(int(piece.get("NumberOfPolys")), j["panels"])
            names = [a.get("Name") for a in piece.find("CellData")]
            self.assertEqual(names, ["normal", "area", "component"])
            areas = [float(x) for x in piece.find("CellData")[1].text.split()]
            self.assertAlmostEqual(sum(areas), j["wetted_area"] + j["base_area"], places=6)
            self.assertEqual(list(Path(d).iterdir()), [out])  # no temporary file left behind

    def test_mesh_bad_body_exits_2_with_line(self):
        with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as f:
            f.write('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = -1\n')
        p = run("mesh", f.name, "--json")
        self.assertEqual(p.returncode, 2)
        self.assertEqual(p.stdout, "")
        self.assertIn(f"{f.name}:4:", p.stderr)

    def test_bad_job_exits_2_with_line(self):
        with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as f:
            f.write("[body]\nhalf_angle_deg = 10\n[flow]\nmach = 0.5\n")
        p = run("run", f.name, "--json")
        self.assertEqual(p.returncode, 2)
        self.assertEqual(p.stdout, "")
        self.assertIn(f"{f.name}:4:", p.stderr)


    def write_job(self, text):
        f = tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False)
        f.write(text)
        f.close()
        return f.name

    def test_linear_panel_job_json_and_cp_vtp(self):
        name = self.write_job('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\n'
                              'cylinder_length = 2\naxial_panels = 12\ncircumferential_panels = 12\n'
                              '[flow]\nmach = [1.5, 2]\nalpha_deg = [0, 3]\n[method]\nmodel = "linear"\n')
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "cp.vtp"
            p = run("run", name, "--json", "--cp", str(out))
            self.assertEqual(p.returncode, 0, p.stderr)
            j = json.loads(p.stdout)
            self.assertEqual(len(j["cases"]), 4)
            self.assertEqual(len(j["derivatives"]), 2)
            for c in j["cases"]:
                self.assertEqual(c["status"], "ok")
                self.assertNotIn("Ch", c)  # no hinged component
            d0 = j["derivatives"][0]
            self.assertGreater(d0["CN_alpha"], 1.5)
            self.assertLess(d0["Cm_alpha"], 0)
            # CN at 3 deg is the derivative times the angle, to first order.
            self.assertAlmostEqual(j["cases"][1]["CN"] / (d0["CN_alpha"] * 3 * 3.14159265 / 180), 1, delta=0.02)
            piece = ET.parse(out).getroot().find("PolyData/Piece")
            names = [a.get("Name") for a in piece.find("CellData")]
            self.assertEqual(sum(n.startswith("Cp ") for n in names), 4)

    def test_cp_vtp_panel_fields(self):
        # Velocity, local Mach number, source strength, panel force and every rule's Cp per case
        # (docs/steady-linear.md, "Panel fields"), checked against what they must satisfy.
        body = ('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 3\n'
                'axial_panels = 16\ncircumferential_panels = 12\n[flow]\nmach = 3\nalpha_deg = [0, 4]\n')
        for model in ["linear", "unified"]:
            with tempfile.TemporaryDirectory() as d:
                out = Path(d) / "cp.vtp"
                p = run("run", self.write_job(body + f'[method]\nmodel = "{model}"\n'), "--json", "--cp", str(out))
                self.assertEqual(p.returncode, 0, p.stderr)
                cases = json.loads(p.stdout)["cases"]
                arrays = {}
                for a in ET.parse(out).iter("DataArray"):
                    if a.get("Name"):
                        width = int(a.get("NumberOfComponents", "1"))
                        v = [float(x) for x in a.text.split()]
                        arrays[a.get("Name")] = [v[i:i + width] for i in range(0, len(v), width)]
                normal, comp = arrays["normal"], [int(c[0]) for c in arrays["component"]]
                forebody = [i for i, c in enumerate(comp) if c != max(comp)]  # the base is the last component
                for case in cases:
                    name = f"M=3 alpha={case['alpha_deg']:g} beta=0"
                    cp = [c[0] for c in arrays["Cp " + name]]
                    force = arrays["force " + name]
                    for axis, key in enumerate(["CA", "CY", "CN"]):  # the forces sum to the loads
                        self.assertAlmostEqual(sum(force[i][axis] for i in forebody), case[key], places=9)
                    velocity = arrays["velocity " + name]
                    for i in forebody:  # exact tangency: the linear velocity lies in the panel
                        self.assertLess(abs(sum(a * b for a, b in zip(velocity[i], normal[i]))), 1e-9)
                    mach_local = [c[0] for c in arrays["mach_local " + name]]
                    self.assertTrue(all(m >= 0 and math.isfinite(m) for m in mach_local))
                    # Faster than the stream where the pressure is below free stream, slower above.
                    for i in forebody:
                        if abs(cp[i]) > 1e-6:
                            self.assertEqual(mach_local[i] > 3, cp[i] < 0)
                    self.assertTrue(any(abs(s[0]) > 0 for s in arrays["source " + name]))
                    rules = {r: [c[0] for c in arrays[f"Cp_{r} {name}"]]
                             for r in ["linear", "slender-body", "second-order", "isentropic"]}
                    if model == "linear":  # the default rule is the isentropic one
                        for i in forebody:
                            self.assertAlmostEqual(rules["isentropic"][i], cp[i], places=12)
                    else:  # the corrected Cp is not the linear chain's
                        self.assertGreater(max(abs(rules["isentropic"][i] - cp[i]) for i in forebody), 1e-3)
                        for i in forebody:  # the linear rule: -2u, u along the body axis here
                            self.assertAlmostEqual(rules["linear"][i], -2 * (velocity[i][0] - 1), places=9)

    def test_vtp_files_hypan_writes_read_back_as_the_same_body(self):
        # mesh -o writes .vtp or .stl, run --cp .vtp; imported, each is the body it came from
        # (vertices to 17 digits, components by name, the base passive): the same derivatives.
        flow = '[flow]\nmach = [2, 6]\nalpha_deg = [2]\n[reference]\narea = 0.785\nlength = 6\n'
        body = ('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 3\n'
                'axial_panels = 12\ncircumferential_panels = 12\n')
        with tempfile.TemporaryDirectory() as d:
            job = Path(d) / "p.toml"
            job.write_text(body + flow)
            self.assertEqual(run("mesh", str(job), "-o", str(Path(d) / "m.vtp")).returncode, 0)
            self.assertEqual(run("mesh", str(job), "-o", str(Path(d) / "m.stl")).returncode, 0)
            self.assertTrue((Path(d) / "m.stl").read_text().startswith("solid "))  # STL, as its name says
            for args in (["mesh", str(job), "-o", str(Path(d) / "m.vtk")], ["run", str(job), "--cp", str(Path(d) / "c.vtk")]):
                p = run(*args)  # a name that says another format is refused, nothing written
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertIn("must be named .vtp", p.stderr)
            self.assertFalse((Path(d) / "m.vtk").exists() or (Path(d) / "c.vtk").exists())
            p = run("run", str(job), "--json", "--cp", str(Path(d) / "cp.vtp"), "--quiet")
            self.assertEqual(p.returncode, 0, p.stderr)
            want = [r["CN_alpha"] for r in json.loads(p.stdout)["derivatives"]]
            for name in ["m.vtp", "cp.vtp", "m.stl"]:
                imported = Path(d) / f"i-{name}.toml"
                imported.write_text(f'[body]\nkind = "mesh"\nfile = "{name}"\n' + flow)
                p = run("run", str(imported), "--json", "--quiet")
                self.assertEqual(p.returncode, 0, p.stderr)
                got = [r["CN_alpha"] for r in json.loads(p.stdout)["derivatives"]]
                for a, b in zip(got, want):
                    self.assertAlmostEqual(a, b, places=10)
            bad = Path(d) / "bad.vtp"  # a damaged file: named, with its line
            bad.write_text((Path(d) / "m.vtp").read_text()[:300])
            imported.write_text('[body]\nkind = "mesh"\nfile = "bad.vtp"\n' + flow)
            p = run("run", str(imported))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("bad.vtp", p.stderr)
            self.assertIn("line", p.stderr)

    def test_wind_axis_derivatives_are_those_of_the_wind_axis_solutions(self):
        head = ('[body]\nkind = "cone"\nhalf_angle_deg = 10\naxial_panels = 12\ncircumferential_panels = 16\n'
                'symmetry = "half"\n[flow]\nmach = 2\nalpha_deg = [1]\n[method]\nmodel = "linear"\n')

        def result(axis):
            p = run("run", self.write_job(head + f'compressibility_axis = "{axis}"\n'), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            return json.loads(p.stdout)
        wind, body = result("wind"), result("body")
        c, d = wind["cases"][0], wind["derivatives"][0]
        self.assertAlmostEqual(d["CN_alpha"] / (c["CN"] / math.radians(1)), 1, delta=2e-3)  # CN is odd in alpha
        self.assertGreater(abs(d["CN_alpha"] / body["derivatives"][0]["CN_alpha"] - 1), 0.05)  # not the body's

    def test_automatic_axis_is_the_bent_noses_own(self):
        head = ('[body]\nkind = "bent-nose"\nnose_length = 3\ndiameter = 1\ncylinder_length = 3\n'
                'nose_deflection_deg = 2\naxial_panels = 24\ncircumferential_panels = 16\nsymmetry = "half"\n'
                '[flow]\nmach = 2.5\nalpha_deg = [-2, 3]\n')
        auto = json.loads(run("run", self.write_job(head), "--json").stdout)
        nose = json.loads(run("run", self.write_job(head + '[method]\ncompressibility_axis = "nose"\n'),
                              "--json").stdout)
        for a, n in zip(auto["cases"], nose["cases"]):
            self.assertAlmostEqual(a["CL"], n["CL"], places=12)
        self.assertEqual(auto["derivatives"][0]["method"]["compressibility_axis"], "nose")
        self.assertIn("bent nose", auto["derivatives"][0]["method_reasons"]["compressibility_axis"])

    def test_compressibility_axis_options_agree_where_they_must(self):
        import h5py
        head = ('[body]\nkind = "bent-nose"\nnose_length = 3\ndiameter = 1\ncylinder_length = 3\n'
                'nose_deflection_deg = DEFL\naxial_panels = 24\ncircumferential_panels = 16\nsymmetry = "half"\n'
                '[flow]\nmach = 2.5\nalpha_deg = [-2, 0, 3]\n[method]\n')

        def cases(defl, axis):
            p = run("run", self.write_job(head.replace("DEFL", defl) + f"compressibility_axis = {axis}\n"), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            return json.loads(p.stdout)["cases"]
        body, nose, wind = (cases("0", a) for a in ('"body"', '"nose"', '"wind"'))
        along = cases("0", f"[{math.cos(math.radians(3))!r}, 0, {math.sin(math.radians(3))!r}]")
        for b, n, w, v in zip(body, nose, wind, along):
            self.assertAlmostEqual(n["CN"], b["CN"], places=12)  # undeflected: the nose axis is the body axis
            if b["alpha_deg"] == 0:
                self.assertAlmostEqual(w["CN"], b["CN"], places=12)  # the wind axis at zero incidence
            if b["alpha_deg"] == 3:  # a case's wind axis is the fixed direction of its free stream
                for key in ("CN", "CA", "Cm"):
                    self.assertAlmostEqual(w[key], v[key], places=10)
                self.assertGreater(abs(w["CN"] / b["CN"] - 1), 0.01)  # another linearisation
        bent, vector = cases("2", '"nose"'), cases("2", "[0.99939082701909576, 0, -0.034899496702500969]")
        for n, v in zip(bent, vector):  # "nose" is the direction (cos 2°, 0, -sin 2°)
            self.assertAlmostEqual(n["CL"], v["CL"], places=10)
            self.assertAlmostEqual(n["Ch"], v["Ch"], places=10)
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "a.h5"
            name = self.write_job(head.replace("DEFL", "2") + 'compressibility_axis = "nose"\n')
            self.assertEqual(run("run", name, "--out", str(out)).returncode, 0)
            with h5py.File(out, "r") as f:
                self.assertEqual(f["meta"].attrs["compressibility_axis"], "nose")
        p = run("run", self.write_job(head.replace("DEFL", "2") + 'compressibility_axis = "wind"\n[motion]\n'
                                      'rigid = ["pitch"]\n'))
        self.assertEqual(p.returncode, 2)
        self.assertIn("steady only", p.stderr)

    def test_wind_axis_warns_with_the_bodys_measure_of_its_error(self):
        head = ('[body]\nkind = "cone"\nhalf_angle_deg = 10\naxial_panels = 8\ncircumferential_panels = 8\n'
                'symmetry = "half"\n[flow]\nmach = [2, 3]\nalpha_deg = [0, 2]\n')
        p = run("run", self.write_job(head + '[method]\ncompressibility_axis = "wind"\n'), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        warnings = json.loads(p.stdout)["warnings"]
        self.assertEqual(len(warnings), 1)
        # beta tan(delta_max) at M 3 on the 8-facet 10 deg cone: sqrt(8) tan 10 deg cos 22.5 deg = 0.46
        self.assertRegex(warnings[0], r'compressibility_axis = "wind".*\(here 0\.46 at M 3\)')
        p = run("run", self.write_job(head), "--json")
        self.assertEqual(json.loads(p.stdout)["warnings"], [])

    def test_failed_cases_keep_their_cp_rows_so_rows_stay_cases(self):
        import h5py
        import numpy as np
        # beta != 0 on a half body fails that case (and only it)
        name = self.write_job('[body]\nkind = "cone"\nhalf_angle_deg = 10\naxial_panels = 8\n'
                              'circumferential_panels = 8\nsymmetry = "half"\n[flow]\nmach = [2, 3]\n'
                              'alpha_deg = [0, 2]\nbeta_deg = [0, 1]\nk = [0, 0.2]\n[motion]\nrigid = ["pitch"]\n'
                              '[output]\nstore_cp = true\n')
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "f.h5"
            p = run("run", name, "--out", str(out))
            self.assertEqual(p.returncode, 4, p.stderr)  # some cases failed
            with h5py.File(out, "r") as f:
                status = [s.decode() for s in f["cases"]["status"]]
                self.assertEqual(status.count("failed"), len(status) // 2)
                for group in ("cp", "cp_motions"):
                    for name_, cp in f[group].items():
                        first = int(cp.attrs["first_case"])
                        rows = cp[:]
                        values = rows["r"] if rows.dtype.names else rows
                        for i in range(values.shape[0]):
                            failed = status[first + i] == "failed"
                            self.assertEqual(bool(np.isnan(values[i]).all()), failed, f"{group}/{name_} row {i}")
                            self.assertFalse(np.isnan(values[i]).any() and not failed)
                self.assertEqual(sum(cp.shape[0] for cp in f["cp"].values()), len(status))

    def test_groups_of_one_mach_share_a_model_and_match_the_json(self):
        import h5py
        # Several k per (body, Mach) are computed as one unit and checkpointed per group: the file
        # holds what --json gives, group by group.
        name = self.write_job('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\n'
                              'cylinder_length = 3\naxial_panels = 16\ncircumferential_panels = 12\n'
                              'symmetry = "half"\n[flow]\nmach = [2, 4]\nalpha_deg = [0, 3]\nk = [0, 0.1, 0.4]\n'
                              '[motion]\nrigid = ["pitch", "plunge"]\n[output]\nstore_cp = true\n')
        p = run("run", name, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "u.h5"
            p = run("run", name, "--out", str(out))
            self.assertEqual(p.returncode, 0, p.stderr)
            steady_models = [line for line in p.stderr.splitlines() if "assembled and factored in" in line]
            self.assertEqual(len(steady_models), 2, p.stderr)  # one per Mach number, not one per group
            with h5py.File(out, "r") as f:
                cases, der = f["cases"][:], f["derivatives"][:]
                self.assertEqual(len(cases), len(j["cases"]))
                for row, c in zip(cases, j["cases"]):
                    self.assertEqual((float(row["mach"]), float(row["k"]), float(row["alpha_deg"])),
                                     (c["mach"], c["k"], c["alpha_deg"]))
                    self.assertEqual(float(row["CN"]), c["CN"])
                    self.assertEqual(float(row["Cm"]), c["Cm"])
                for row, r in zip(der, j["derivatives"]):
                    self.assertEqual((float(row["mach"]), float(row["k"])), (r["mach"], r["k"]))
                    self.assertEqual(float(row["Cmq_plus_Cmalphadot"]), r["Cmq_plus_Cmalphadot"])
                self.assertEqual(len(f["cp"]), 6)
                for cp in f["cp"].values():
                    self.assertEqual(cp.shape[0], 2)
                self.assertEqual(sorted(float(cp.attrs["k"]) for cp in f["cp_motions"].values()), [0.1, 0.1, 0.4, 0.4])

    def test_unified_job_reports_the_equivalent_mach_in_json_and_hdf5(self):
        import h5py
        name = self.write_job('[body]\nkind = "cone"\nhalf_angle_deg = 10\naxial_panels = 12\n'
                              'circumferential_panels = 16\nsymmetry = "half"\n'
                              '[flow]\nmach = [2, 10]\nalpha_deg = [0, 2]\n[method]\nmodel = "unified"\n'
                              '[motion]\nrigid = ["pitch", "plunge"]\n')
        p = run("run", name, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        rows = {d["mach"]: d for d in j["derivatives"]}
        self.assertLess(rows[2.0]["mach_equivalent"], 2.0)
        self.assertGreater(rows[10.0]["superinclination_margin"], 0.1)  # the linear model fails at M 10
        self.assertGreater(rows[10.0]["corrected_panels"], 0)
        self.assertEqual(rows[10.0]["clamped_panels"], 0)
        for d in rows.values():  # exact cone theory: CN_alpha 1.82 (M 2), 1.92 (M 10), within the mesh's error
            self.assertAlmostEqual(d["CN_alpha"] / (1.818 if d["mach"] == 2 else 1.922), 1, delta=0.03)
            self.assertGreater(d["CNq_plus_CNalphadot"], 1.4)
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "u.h5"
            p = run("run", name, "--out", str(out))
            self.assertEqual(p.returncode, 0, p.stderr)
            with h5py.File(out, "r") as f:
                t = f["derivatives"][:]
                self.assertIn("mach_equivalent", t.dtype.names)
                self.assertAlmostEqual(float(t["mach_equivalent"][1]), rows[10.0]["mach_equivalent"], places=12)
                self.assertEqual(f["meta"].attrs["model"], "unified")
                self.assertEqual(f["meta"].attrs["steady_euler"], "auto")
                self.assertEqual(f["meta"].attrs["influence_mach"], "auto")
                self.assertEqual(f["meta"].attrs["boundary_condition"], "tangency")
                self.assertEqual(f["meta"].attrs["blunt_faces"], "modified-newtonian")
                self.assertEqual(f["meta"].attrs["spherical_cap"], "newtonian")
                # the automatic choices, per row: in the table and with their reasons in /meta
                method = [m.decode() for m in t["method"]]
                self.assertIn("steady_euler=cone", method[0])  # K = 2 tan 10 deg = 0.35
                self.assertIn("steady_euler=shock-expansion", method[1])  # K = 1.76
                choices = json.loads(f["meta"].attrs["method_choices"])
                self.assertTrue(any(c["key"] == "steady_euler" and c["mach"] == 10 and "K = " in c["reason"]
                                    for c in choices))
        for d in rows.values():  # the same choices in the JSON, each with its reason
            self.assertEqual(set(d["method"]), {"compressibility_axis", "influence_mach", "steady_euler"})
            self.assertEqual(set(d["method_reasons"]), set(d["method"]))
        self.assertEqual(rows[2.0]["method"]["steady_euler"], "cone")
        self.assertEqual(rows[10.0]["method"]["steady_euler"], "shock-expansion")
        p = run("run", self.write_job('[body]\nkind = "frustum"\nhalf_angle_deg = 10\nnose_radius_ratio = 0.5\n'
                                      'axial_panels = 6\ncircumferential_panels = 12\n'
                                      '[flow]\nmach = 4\n[method]\nmodel = "unified"\n'), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)  # the flat face: Newtonian, and the choice said
        self.assertEqual(json.loads(p.stdout)["derivatives"][0]["method"]["blunt_faces"], "modified-newtonian")

    def test_bent_nose_reports_the_hinge_moment(self):
        name = self.write_job('[body]\nkind = "bent-nose"\nnose_length = 3\ndiameter = 1\ncylinder_length = 3\n'
                              'nose_deflection_deg = 2\naxial_panels = 16\ncircumferential_panels = 12\n'
                              '[flow]\nmach = 2\nalpha_deg = [-2, 0]\n')
        p = run("run", name, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        cases = json.loads(p.stdout)["cases"]
        self.assertTrue(all("Ch" in c for c in cases))
        # The components' loads add up to the body's.
        for c in cases:
            self.assertEqual(sorted(c["components"]), ["afterbody", "nose"])
            for key in ["CN", "CA", "Cm"]:
                self.assertAlmostEqual(sum(v[key] for v in c["components"].values()), c[key], places=12)
        # At alpha = 0 the nose-up bend lifts the nose: an upward force on the nose, ahead of the
        # hinge, so a nose-up (positive) hinge moment, and a nose-down moment about the apex.
        nose = cases[1]["components"]["nose"]
        self.assertGreater(nose["CN"], 0)
        self.assertGreater(cases[1]["Ch"], 0)
        self.assertLess(nose["Cm"], 0)

    def test_a_mach_number_just_above_one_fails_its_case_not_the_job(self):
        # The unified model's cone table cannot be solved just above M = 1 (shocks too weak): that
        # Mach number's case fails with the reason and the others run (it was exit 2 for the job,
        # blaming a 'half_angle' the job does not have).
        name = self.write_job('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 4\n'
                              'axial_panels = 20\ncircumferential_panels = 12\nsymmetry = "half"\n'
                              '[flow]\nmach = [1.05, 2]\nalpha_deg = 2\nreynolds_number = 1e7\n')
        p = run("run", name, "--json")
        self.assertEqual(p.returncode, 4, p.stderr)
        j = json.loads(p.stdout)
        self.assertEqual([c["status"] for c in j["cases"]], ["failed", "ok"])
        self.assertIn("cone table cannot be built at M = 1.05", j["cases"][0]["message"])
        self.assertNotIn("'half_angle'", p.stderr)

    def test_superinclined_panels_fail_the_case_with_the_mach_line(self):
        name = self.write_job('[body]\nkind = "cone"\nhalf_angle_deg = 10\naxial_panels = 6\n'
                              'circumferential_panels = 12\n[flow]\nmach = [2, 6]\n[method]\nmodel = "linear"\n')
        p = run("run", name, "--json")
        self.assertEqual(p.returncode, 4, p.stderr)
        j = json.loads(p.stdout)
        self.assertEqual([c["status"] for c in j["cases"]], ["ok", "failed"])
        self.assertIn(f"{name}:7:", j["cases"][1]["message"])
        self.assertIn("below M = 5.", j["cases"][1]["message"])
        self.assertIn("superinclined", p.stderr)

    def test_bad_panel_job_keys_exit_2_with_line(self):
        for text, line in [('[body]\nkind = "cone"\nhalf_angle_deg = 10\n[flow]\nmach = 2\n[method]\npressure = "exact"\n', 7),
                           ('[body]\nkind = "cone"\nhalf_angle_deg = 10\n[flow]\nmach = 2\n[method]\nbase_pressure = "x"\n', 7),
                           ('[body]\nkind = "cone"\nhalf_angle_deg = 10\n[flow]\nmach = 2\n[method]\nbase_pressure = -3\n', 7),
                           ('[body]\nkind = "cone"\nhalf_angle_deg = 10\n[flow]\nmach = 2\n[method]\ndisplacement = "yes"\n', 7),
                           # the displacement thickness needs a flight condition
                           ('[body]\nkind = "cone"\nhalf_angle_deg = 10\n[flow]\nmach = 2\n[method]\n'
                            'displacement = "effective-body"\n', 7),
                           ('[body]\nkind = "cone"\nhalf_angle_deg = 10\n[flow]\nmach = 2\n[output]\ncpp = "a.vtp"\n', 7)]:
            name = self.write_job(text)
            p = run("run", name, "--json")
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertEqual(p.stdout, "")
            self.assertIn(f"{name}:{line}:", p.stderr)


    SWEEP_JOB = ('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 4\n'
                 'axial_panels = 40\ncircumferential_panels = 24\n'
                 '[flow]\nmach = [1.5, 1.7, 1.9, 2.1, 2.3, 2.5, 2.7, 2.9]\nalpha_deg = [0, 2, 4]\n')

    def test_out_hdf5_is_readable_by_h5py_and_pandas(self):
        import h5py
        import pandas as pd
        name = self.write_job('[body]\nkind = "bent-nose"\nnose_length = 3\ndiameter = 1\ncylinder_length = 3\n'
                              'nose_deflection_deg = 2\naxial_panels = 16\ncircumferential_panels = 12\n'
                              '[flow]\nmach = [1.8, 2.2]\nalpha_deg = [0, 2]\n')
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "r.h5"
            p = run("run", name, "--out", str(out), "--json", "--quiet")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(p.stderr, "")
            j = json.loads(p.stdout)
            self.assertEqual(sorted(x.name for x in Path(d).iterdir()), ["r.h5"])  # parts merged and removed
            with h5py.File(out) as f:
                cases = f["cases"][...]
                self.assertEqual(len(cases), 4)
                for row, c in zip(cases, j["cases"]):
                    for k in ["mach", "alpha_deg", "CN", "CA", "Cm", "Ch", "xcp"]:
                        self.assertEqual(row[k], c[k])
                    self.assertEqual(row["status"].decode(), c["status"])
                self.assertEqual(f["cp/group_0001"].shape, (2, f["geometry/panels"].shape[0]))
                self.assertEqual(f["cp/group_0001"].attrs["first_case"], 2)
                self.assertEqual(f["meta"].attrs["complete"], "true")
                self.assertIn("bent-nose", f["meta"].attrs["job_text"])
                self.assertEqual(len(f["derivatives"]), 2)
            df = pd.read_hdf(out, "cases")
            self.assertEqual(list(df["CN"]), [c["CN"] for c in j["cases"]])
            plot = subprocess.run([sys.executable, str(SOURCE / "python" / "plot_results.py"), str(out),
                                   "--out", d], capture_output=True, text=True, timeout=120)
            self.assertEqual(plot.returncode, 0, plot.stderr)
            for png in ["derivatives.png", "cp_meridians.png"]:
                self.assertGreater((Path(d) / png).stat().st_size, 10000)
            p = run("inspect", str(out))
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("Ch", p.stdout)
            self.assertIn("hypan_version", p.stdout)
            bad = Path(d) / "bad.h5"
            bad.write_text("not hdf5")
            self.assertEqual(run("inspect", str(bad)).returncode, 2)

    def test_harmonic_job_json_hdf5_and_mode_files(self):
        import h5py
        import numpy as np
        body = ('[body]\nkind = "bent-nose"\nnose_length = 3\ndiameter = 1\ncylinder_length = 3\n'
                'nose_deflection_deg = 2\naxial_panels = 12\ncircumferential_panels = 12\n')
        with tempfile.TemporaryDirectory() as d:
            # A mode file: the rigid pitch about x = 3 given at the vertices of the mesh (vertex order
            # of `hypan mesh -o`), which must reproduce the rigid pitch's loads.
            job = Path(d) / "j.toml"
            job.write_text(body + '[flow]\nmach = 2\n')
            vtp = Path(d) / "m.vtp"
            self.assertEqual(run("mesh", str(job), "-o", str(vtp)).returncode, 0)
            pts = ET.parse(vtp).getroot().find(".//Points/DataArray").text.split()
            xyz = [tuple(map(float, pts[i:i + 3])) for i in range(0, len(pts), 3)]
            with open(Path(d) / "pitch.csv", "w") as f:
                f.write("vertex,dx,dy,dz\n")
                for i, (x, y, z) in enumerate(xyz):
                    f.write(f"{i},{z:.17g},0,{-(x - 3.0):.17g}\n")
            job.write_text(body + '[flow]\nmach = 2\nalpha_deg = [0, 2]\nk = [0, 0.2]\n'
                           '[reference]\nmoment_center = [3, 0, 0]\n'
                           '[motion]\nrigid = ["pitch", "plunge"]\nmodes = [{name = "vpitch", file = "pitch.csv"}]\n')
            out = Path(d) / "r.h5"
            p = run("run", str(job), "--json", "--out", str(out), "--quiet")
            self.assertEqual(p.returncode, 0, p.stderr)
            j = json.loads(p.stdout)
            # In-phase and out-of-phase panel Cp per motion in the .vtp; each steady Cp once.
            cpv = Path(d) / "cp.vtp"
            self.assertEqual(run("run", str(job), "--cp", str(cpv), "--quiet").returncode, 0)
            names = [a.get("Name") for a in ET.parse(cpv).getroot().iter("DataArray")]
            self.assertIn("Cp_re vpitch M=2 k=0.2 alpha=2 beta=0", names)
            self.assertIn("Cp_im pitch M=2 k=0.2 alpha=0 beta=0", names)
            self.assertEqual(names.count("Cp M=2 alpha=0 beta=0"), 1)
            k0, k1 = [r for r in j["derivatives"]]
            for r in (k0, k1):
                for key in ["CNq_plus_CNalphadot", "Cmq_plus_Cmalphadot", "CN_alphadot", "Cm_alphadot", "CN_q",
                            "Cm_q", "k_eval"]:
                    self.assertIn(key, r)
                self.assertAlmostEqual(r["CN_q"] + r["CN_alphadot"], r["CNq_plus_CNalphadot"], places=12)
            self.assertEqual(k0["k_eval"], 0.001)
            self.assertEqual(k1["k_eval"], 0.2)
            self.assertNotIn("motions", j["cases"][0])  # k = 0: no oscillation loads
            c = j["cases"][2]
            self.assertEqual(c["k"], 0.2)
            for m in ["pitch", "plunge", "vpitch"]:
                for key in ["CN", "CA", "CY", "Cm", "Cn", "Cl", "Ch"]:
                    self.assertEqual(sorted(c["motions"][m][key]), ["im", "re"])
            for key in ["CN", "Cm", "Ch"]:
                for part in ["re", "im"]:
                    self.assertAlmostEqual(c["motions"]["vpitch"][key][part], c["motions"]["pitch"][key][part], places=9)
            self.assertEqual(c["gaf"]["modes"], ["pitch", "plunge", "vpitch"])
            self.assertAlmostEqual(c["gaf"]["re"][1][0], c["motions"]["pitch"]["CN"]["re"], places=12)
            self.assertAlmostEqual(c["gaf"]["im"][0][0], c["motions"]["pitch"]["Cm"]["im"], places=12)
            with h5py.File(out) as f:
                self.assertIn("CN_q", f["derivatives"].dtype.names)
                motions = f["motions"][...]
                self.assertEqual(len(motions), 2 * 3)  # the two k = 0.2 cases, three motions each
                row = [r for r in motions if r["case"] == 2 and r["motion"] == b"pitch"][0]
                self.assertEqual(row["CN_re"], c["motions"]["pitch"]["CN"]["re"])
                self.assertEqual(row["Ch_im"], c["motions"]["pitch"]["Ch"]["im"])
                self.assertEqual(len(f["gaf"]), 2 * 9)
                import pandas as pd
                self.assertEqual(len(pd.read_hdf(out, "motions")), 6)  # flat columns: pandas reads them
                # The motions' complex panel Cp, [case, motion, panel] as {r, i}: integrated over the
                # forebody it gives the motion loads of /motions.
                cm = f["cp_motions/group_0001"]
                self.assertEqual(cm.dtype, np.complex128)
                self.assertEqual(cm.attrs["motions"], "pitch,plunge,vpitch")
                self.assertEqual(cm.attrs["first_case"], 2)
                g = f["geometry"]
                names = g.attrs["component_names"].split(",")
                fore = np.array([names[c] != "base" for c in g["components"][:, 0]])
                a, nz = g["areas"][:, 0], g["normals"][:, 2]
                cn = -(cm[0, 0, :] * a * nz)[fore].sum() / j["reference"]["area"]
                self.assertAlmostEqual(cn.real, c["motions"]["pitch"]["CN"]["re"], places=10)
                self.assertAlmostEqual(cn.imag, c["motions"]["pitch"]["CN"]["im"], places=10)
            # Without [motion] (pitch and plunge by default), a k = 0 group of a sweep with k > 0
            # still carries the k -> 0 derivatives; groups run side by side (small body) or one
            # thread at a time give the same file.
            job2 = Path(d) / "j2.toml"
            job2.write_text(body + '[flow]\nmach = [1.8, 2.2, 2.6]\nk = [0, 0.2]\n')
            outs = []
            for name, env in (("c.h5", {}), ("s.h5", {"OMP_NUM_THREADS": "1"})):
                outs.append(Path(d) / name)
                p = subprocess.run([HYPAN, "run", str(job2), "--out", str(outs[-1]), "--quiet"], capture_output=True,
                                   text=True, timeout=120, env={**os.environ, **env})
                self.assertEqual(p.returncode, 0, p.stderr)
            with h5py.File(outs[0]) as a, h5py.File(outs[1]) as b:
                self.assertEqual(a["derivatives"]["k_eval"][0], 0.001)
                self.assertNotEqual(a["derivatives"]["CN_q"][0], 0.0)
                for t in ["cases", "derivatives", "motions", "gaf"]:
                    self.assertTrue((a[t][...] == b[t][...]).all(), t)
            # A bad mode file stops the job with its file and line (exit 2).
            (Path(d) / "pitch.csv").write_text("vertex,dx,dy,dz\n0,1,2\n")
            p = run("run", str(job))
            self.assertEqual(p.returncode, 2)
            self.assertIn("pitch.csv:2", p.stderr)
            # Yaw on a half body is refused per Mach/k row, with the reason.
            job.write_text(body.replace("cylinder_length = 3\n", "cylinder_length = 3\nsymmetry = \"half\"\n") +
                           '[flow]\nmach = 2\nk = 0.1\n[motion]\nrigid = ["yaw"]\n')
            p = run("run", str(job), "--json")
            self.assertEqual(p.returncode, 4, p.stderr)
            self.assertIn("symmetric", json.loads(p.stdout)["derivatives"][0]["message"])

    def test_explicit_case_list_in_json_and_hdf5(self):
        import h5py
        name = self.write_job('[body]\nhalf_angle_deg = 10\naxial_panels = 10\ncircumferential_panels = 12\n'
                              '[[case]]\nmach = 2\nalpha_deg = 2\n[[case]]\nmach = 3\nalpha_deg = 4\nbeta_deg = 1\n'
                              '[[case]]\nmach = 2\nalpha_deg = 5\nk = 0.2\n')
        p = run("run", name, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        self.assertEqual([(c["mach"], c["alpha_deg"], c["beta_deg"], c["k"]) for c in j["cases"]],
                         [(2, 2, 0, 0), (2, 5, 0, 0.2), (3, 4, 1, 0)])
        self.assertEqual([(d["mach"], d["k"]) for d in j["derivatives"]], [(2, 0), (2, 0.2), (3, 0)])
        self.assertIn("pitch", j["cases"][1]["motions"])
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "e.h5"
            self.assertEqual(run("run", name, "--out", str(out), "--quiet").returncode, 0)
            with h5py.File(out) as f:
                self.assertEqual(len(f["cases"]), 3)
                self.assertEqual(f["meta"].attrs["groups_total"], 3)
                self.assertEqual(f["cases"]["CN"][2], j["cases"][2]["CN"])

    def test_killed_run_resumes_to_the_same_file(self):
        import h5py
        import signal
        name = self.write_job(self.SWEEP_JOB)
        with tempfile.TemporaryDirectory() as d:
            ref = Path(d) / "ref.h5"
            self.assertEqual(run("run", name, "--out", str(ref), "--quiet").returncode, 0)
            for sig in (signal.SIGKILL, signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
                out = Path(d) / f"run{int(sig)}.h5"
                parts = Path(str(out) + ".parts")
                proc = subprocess.Popen([HYPAN, "run", name, "--out", str(out)],
                                        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
                # No timed poll: the groups run one after another (1,920 panels), so the third
                # group's steady model is built only after the second group's part is written.
                started = []
                for line in proc.stderr:
                    if "assembled and factored in" in line:
                        started.append(line)
                        if len(started) == 3:
                            break
                self.assertEqual(len(started), 3, "the run ended before its third group")
                if sig == signal.SIGTERM:  # a second run on the same file meanwhile: refused, names the holder
                    p = run("run", name, "--out", str(out), "--resume", "--quiet")
                    self.assertEqual(p.returncode, 2, p.stderr)
                    self.assertIn(f"PID {proc.pid}", p.stderr)
                proc.send_signal(sig)
                proc.wait(timeout=60)
                err = proc.stderr.read()
                proc.stderr.close()
                done = len(list(parts.glob("group_*.h5")))
                self.assertGreaterEqual(done, 2)
                self.assertLess(done, 8, "the run finished before the signal: make the job slower")
                if sig != signal.SIGKILL:  # clean stop: exit 128 + signal, a partial file with what was done
                    self.assertEqual(proc.returncode, 128 + int(sig), err)
                    self.assertIn("interrupted", err)
                    with h5py.File(out) as f:
                        self.assertEqual(f["meta"].attrs["complete"], "false")
                        self.assertEqual(len(f["cases"]), 3 * done)
                # Without --resume the run refuses to overwrite the parts.
                p = run("run", name, "--out", str(out), "--quiet")
                self.assertEqual(p.returncode, 2)
                self.assertIn("--resume", p.stderr)
                p = run("run", name, "--out", str(out), "--resume")
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertIn("resuming", p.stderr)
                self.assertFalse(parts.exists())
                with h5py.File(out) as a, h5py.File(ref) as b:
                    self.assertEqual(a["cases"][...].tolist(), b["cases"][...].tolist())
                    for g in b["cp"]:
                        self.assertTrue((a["cp"][g][...] == b["cp"][g][...]).all())


    def test_body_parameter_sweep_in_json_and_hdf5(self):
        import h5py
        import pandas as pd
        name = self.write_job('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\n'
                              'cylinder_length = [2, 4]\naxial_panels = 20\ncircumferential_panels = 12\n'
                              '[flow]\nmach = [1.8, 2.2]\nalpha_deg = [0, 2]\n')
        p = run("run", name, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        self.assertEqual(len(j["cases"]), 8)
        self.assertEqual([c["body"]["cylinder_length"] for c in j["cases"]], [2] * 4 + [4] * 4)
        self.assertEqual([c["reference"]["length"] for c in j["cases"]], [5] * 4 + [7] * 4)  # "body" per body
        self.assertEqual(len(j["derivatives"]), 4)
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "s.h5"
            self.assertEqual(run("run", name, "--out", str(out), "--quiet").returncode, 0)
            with h5py.File(out) as f:
                self.assertEqual(list(f["cases"]["body_cylinder_length"]), [2] * 4 + [4] * 4)
                self.assertEqual([f["cp"][g].attrs["body"] for g in sorted(f["cp"])], [0, 0, 1, 1])
                self.assertEqual(f["geometry/body_0001"].attrs["body_cylinder_length"], 4)
                for row, c in zip(f["cases"][...], j["cases"]):
                    self.assertEqual(row["CN"], c["CN"])
            df = pd.read_hdf(out, "derivatives")
            self.assertEqual(list(df["body_cylinder_length"]), [2, 2, 4, 4])
            plot = subprocess.run([sys.executable, str(SOURCE / "python" / "plot_results.py"), str(out), "--out", d],
                                  capture_output=True, text=True, timeout=120)
            self.assertEqual(plot.returncode, 0, plot.stderr)
        self.assertEqual(run("run", name, "--cp", "x.vtp").returncode, 2)  # one mesh per .vtp

    SMALL_JOB = ('[body]\nhalf_angle_deg = 10\naxial_panels = 6\ncircumferential_panels = 8\n'
                 '[flow]\nmach = [2]\nalpha_deg = [0, 2]\n')

    def test_inspect_rejects_malformed_result_files(self):
        import h5py
        import shutil
        name = self.write_job(self.SMALL_JOB)
        with tempfile.TemporaryDirectory() as d:
            good = Path(d) / "good.h5"
            self.assertEqual(run("run", name, "--out", str(good), "--quiet").returncode, 0)

            def attr_array(f):
                del f["meta"].attrs["reference_area"]
                f["meta"].attrs["reference_area"] = [1.0] * 1000

            def string_array(f):
                f["meta"].attrs["model"] = ["a", "b", "c"]

            def text_number(f):
                del f["meta"].attrs["reference_length"]
                f["meta"].attrs["reference_length"] = "abc"

            def table_2d(f):
                del f["cases"]
                f["cases"] = [[1.0, 2.0], [3.0, 4.0]]

            for edit, named in [(attr_array, "reference_area"), (string_array, "model"),
                                (text_number, "reference_length"), (table_2d, "/cases")]:
                bad = Path(d) / f"{edit.__name__}.h5"
                shutil.copy(good, bad)
                with h5py.File(bad, "a") as f:
                    edit(f)
                for extra in ([], ["--json"]):
                    p = run("inspect", str(bad), *extra)
                    self.assertEqual(p.returncode, 2, f"{edit.__name__}: {p.stderr}")
                    self.assertIn(str(bad), p.stderr)
                    self.assertIn(named, p.stderr)

    def test_out_must_be_a_new_file_or_a_hypan_result_file(self):
        name = self.write_job(self.SMALL_JOB)
        other = self.write_job(self.SMALL_JOB.replace("[0, 2]", "[0, 3]"))
        with tempfile.TemporaryDirectory() as d:
            d = Path(d)
            junk = d / "junk.h5"
            junk.write_bytes(os.urandom(4096))
            job_copy = d / "job.toml"
            job_copy.write_text(self.SMALL_JOB)
            for out, why in [("/dev/null", "not a regular file"), (str(d), "not a regular file"),
                             (str(d / "no" / "r.h5"), "does not exist"), (str(job_copy), "not a result file"),
                             (str(junk), "not a result file"), ("", "empty")]:
                before = Path(out).read_bytes() if Path(out).is_file() else None
                for extra in ([], ["--resume"]):
                    p = run("run", name, "--out", out, "--quiet", *extra)
                    self.assertEqual(p.returncode, 2, f"{out}: {p.stderr}")
                    self.assertIn(why, p.stderr)
                    self.assertIn(f"--out {out}" if out else "--out", p.stderr)
                    self.assertEqual(p.stdout, "")
                    if before is not None:
                        self.assertEqual(Path(out).read_bytes(), before, out)
            self.assertEqual(sorted(x.name for x in d.iterdir()), ["job.toml", "junk.h5"])
            # A result file of hypan: replaced by a new run; --resume only for the same job.
            r = d / "r.h5"
            self.assertEqual(run("run", other, "--out", str(r), "--quiet").returncode, 0)
            before = r.read_bytes()
            p = run("run", name, "--out", str(r), "--resume", "--quiet")
            self.assertEqual(p.returncode, 2)
            self.assertIn("different job", p.stderr)
            self.assertEqual(r.read_bytes(), before)
            # Temporaries of dead writers go; a live process's stays.
            dead, live = d / "r.h5.tmp-999999999", d / f"r.h5.tmp-{os.getpid()}"
            dead.write_text("x")
            live.write_text("x")
            self.assertEqual(run("run", name, "--out", str(r), "--quiet").returncode, 0)
            self.assertFalse(dead.exists())
            self.assertTrue(live.exists())
            self.assertEqual(run("run", name, "--out", str(r), "--resume", "--quiet").returncode, 0)
        p = run("run", name, "--shard", "0/2")
        self.assertEqual(p.returncode, 2)
        self.assertIn("--shard needs --out", p.stderr)

    def test_cp_path_is_checked_before_any_case_runs(self):
        name = self.write_job('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\n'
                              'cylinder_length = 2\naxial_panels = 12\ncircumferential_panels = 12\n'
                              '[flow]\nmach = [2]\nalpha_deg = [0]\n[method]\nmodel = "linear"\n')
        with tempfile.TemporaryDirectory() as d:
            targets = [(str(Path(d) / "no" / "cp.vtp"), "does not exist"), (d, "not a regular file")]
            if os.geteuid() != 0:  # root writes into read-only folders
                ro = Path(d) / "ro"
                ro.mkdir()
                ro.chmod(0o500)
                targets.append((str(ro / "cp.vtp"), "not writable"))
            if Path("/proc/self").exists():  # a folder where even root creates no file
                targets.append(("/proc/hypan-cp.vtp", "cannot create a file in the folder /proc"))
            for cp, why in targets:
                p = run("run", name, "--cp", cp)
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertIn(f"--cp {cp}", p.stderr)
                self.assertIn(why, p.stderr)
                self.assertEqual(p.stdout, "")  # no case ran
            p = run("mesh", name, "-o", str(Path(d) / "no" / "m.vtp"))
            self.assertEqual(p.returncode, 2)
            self.assertIn("does not exist", p.stderr)
            if Path("/proc/self").exists():
                p = run("mesh", name, "-o", "/proc/hypan-mesh.vtp")
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertIn("cannot create a file in the folder /proc", p.stderr)
            self.assertEqual([x.name for x in Path(d).rglob("*tmp*")], [])
            self.assertEqual([x.name for x in Path(d).rglob("*probe*")], [])

    def test_a_run_whose_every_case_failed_leaves_earlier_outputs_as_they_were(self):
        good = self.write_job('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\n'
                              'cylinder_length = 2\naxial_panels = 12\ncircumferential_panels = 12\n'
                              '[flow]\nmach = [2]\nalpha_deg = [0, 2]\n[method]\nmodel = "linear"\n')
        # M 3.5: the 18.9 deg ogive tip is superinclined, so the linear model fails every case.
        failing = self.write_job(Path(good).read_text().replace("mach = [2]", "mach = [3.5]"))
        with tempfile.TemporaryDirectory() as d:
            out, cp = Path(d) / "r.h5", Path(d) / "cp.vtp"
            self.assertEqual(run("run", good, "--out", str(out), "--quiet").returncode, 0)
            self.assertEqual(run("run", good, "--cp", str(cp), "--quiet").returncode, 0)
            before = out.read_bytes(), cp.read_bytes()
            p = run("run", failing, "--out", str(out), "--quiet")
            self.assertEqual(p.returncode, 4, p.stderr)
            self.assertIn(f"every case failed: {out} (an earlier run's results) is left as it was", p.stderr)
            p = run("run", failing, "--cp", str(cp), "--quiet")
            self.assertEqual(p.returncode, 4, p.stderr)
            self.assertIn(f"every case failed: {cp} (an earlier run's panel file) is left as it was", p.stderr)
            self.assertEqual((out.read_bytes(), cp.read_bytes()), before)
            # With nothing there to keep, the failures are written: a sweep's record of them.
            fresh = Path(d) / "fresh.h5"
            self.assertEqual(run("run", failing, "--out", str(fresh), "--quiet").returncode, 4)
            self.assertTrue(fresh.exists())
            self.assertEqual(sorted(x.name for x in Path(d).iterdir()), ["cp.vtp", "fresh.h5", "r.h5"])

    def test_a_stream_not_supersonic_along_the_compressibility_axis_fails_its_case(self):
        # M cos(theta) <= 1: the Mach cones along the axis no longer bound the domain of dependence.
        # (From 50 deg at M 2 the windward panels pass the normal shock's stagnation pressure: held
        # at it, test_pressures_beyond_a_normal_shocks_stagnation_are_held_at_it.)
        body = ('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 2\n'
                'axial_panels = 12\ncircumferential_panels = 12\n')
        for flow, method, bad in (("mach = [2]\nalpha_deg = [0, 40, 61, 89.999]", "", {61.0, 89.999}),
                                  ("mach = [2]\nalpha_deg = [0]", "compressibility_axis = [1e-300, 0, 1]\n", {0.0})):
            name = self.write_job(f"{body}[flow]\n{flow}\n[method]\n{method}")
            p = run("run", name, "--json")
            self.assertEqual(p.returncode, 4, p.stderr)
            for c in json.loads(p.stdout)["cases"]:
                failed = c["alpha_deg"] in bad
                self.assertEqual(c["status"], "failed" if failed else "ok", c)
                if failed:
                    self.assertIn("not supersonic along the compressibility axis: M cos(theta) = ", c["message"])

    def test_geometry_beyond_double_precision_is_refused(self):
        def ogive(extra):
            return self.write_job('[body]\nkind = "ogive-cylinder"\ndiameter = 1\naxial_panels = 12\n'
                                  f'circumferential_panels = 12\n{extra}[flow]\nmach = [2]\n')
        for extra, key, line in (("nose_length = 1e8\n", "nose_length", 6),
                                 ("nose_length = 3\ncylinder_length = 1e12\n", "cylinder_length", 7)):
            p = run("run", ogive(extra))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(f":{line}:", p.stderr)
            self.assertIn("diameters long: bodies longer than 1000 diameters are not resolved", p.stderr)
        self.assertEqual(run("run", ogive("nose_length = 3\ncylinder_length = 990\n"), "--quiet").returncode, 0)
        with tempfile.TemporaryDirectory() as d:
            tri = Path(d) / "cone.tri"
            tri.write_text(cone_tri(10, 1, 8, 12))
            def mesh(extra):
                return self.write_job(f'[body]\nkind = "mesh"\nfile = "{tri}"\n{extra}[flow]\nmach = [2]\n'
                                      '[reference]\narea = 1\nlength = 1\n')
            p = run("run", mesh("translate = [1e15, 0, 0]\n"))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("'translate'", p.stderr)
            self.assertIn("of its own sizes from the origin (at most 10000", p.stderr)
            self.assertEqual(run("run", mesh("translate = [5, 0, 0]\n"), "--quiet").returncode, 0)
            # The half y >= 0 of a body, not a whole one solved twice over.
            p = run("run", mesh('symmetry = "half"\nbase = "open"\n'))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("'symmetry'", p.stderr)
            self.assertIn('symmetry = "half" takes the half y >= 0 of a body', p.stderr)
            # A shell inside another is no body: its panels would sit in the flow's interior.
            tri.write_text(merged_tri((cone_tri(10, 1, 8, 12), 0.0), (cone_tri(5, 0.6, 6, 12), 0.3)))
            p = run("run", mesh(""))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("1 of its 2 closed shells lie inside another surface", p.stderr)
            tri.write_text(merged_tri((cone_tri(10, 1, 8, 12), 0.0), (cone_tri(10, 1, 8, 12), 2.0)))
            self.assertEqual(run("run", mesh(""), "--quiet").returncode, 0)  # two bodies in tandem

    def test_an_open_base_carries_no_base_pressure_and_says_so(self):
        body = ('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 2\n'
                'axial_panels = 12\ncircumferential_panels = 12\nbase = "{}"\n[flow]\nmach = [2]\nalpha_deg = [0]\n')
        for value in ('"vacuum"', "-0.1", '"correlation"'):
            p = run("run", self.write_job(body.format("open") + f"[method]\nbase_pressure = {value}\n"))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("'base_pressure'", p.stderr)
            self.assertIn("base_pressure needs a base, and this body has none", p.stderr)
        flight = "reynolds_number = 2e7\n"
        for base, expected in (("open", "none"), ("closed", "correlation")):
            p = run("run", self.write_job(body.format(base) + flight), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            j = json.loads(p.stdout)
            self.assertEqual(j["derivatives"][0]["method"]["base_pressure"], expected)
            self.assertEqual(j["cases"][0]["CA_base"] > 0, base == "closed")
        self.assertIn("the body has no base", json.loads(run("run", self.write_job(body.format("open") + flight),
                                                             "--json").stdout)["derivatives"][0]["method_reasons"]["base_pressure"])

    def test_a_cases_centre_of_pressure_is_the_same_for_every_moment_centre(self):
        # Cm(x, z) = Cm(0) + (x CN - z CA)/L: the line of action crosses the axis at one point.
        job = ('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 2\n'
               'axial_panels = 12\ncircumferential_panels = 12\n[flow]\nmach = [2]\nalpha_deg = [4]\n'
               '[reference]\nlength = 1.5\nmoment_center = {}\n')
        xcp = []
        for centre in ("[0, 0, 0]", "[1, 0.3, -0.2]", "[3, 0, 0.5]"):
            p = run("run", self.write_job(job.format(centre)), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            c = json.loads(p.stdout)["cases"][0]
            self.assertGreater(abs(c["CA"]), 0.01)
            xcp.append(c["xcp"])
        self.assertAlmostEqual(xcp[1], xcp[0], delta=1e-9)
        self.assertAlmostEqual(xcp[2], xcp[0], delta=1e-9)

    def test_planforms_references_and_modes_that_cannot_be_solved_are_refused(self):
        wing = '[body]\nkind = "none"\n[[surface]]\nroot_chord = 1.0\nspan = {span}\n{extra}[flow]\nmach = 2.0\n'
        # Both edges' sweeps within [-80, 80]: tip_chord = 1e4 on a unit span used to overflow the stack.
        for span, extra, words in (
                ("1.0", "tip_chord = 1e4\n", "the leading edge is swept atan((root_chord - tip_chord) / span) = -89.99"),
                ("1e-3", "sweep_deg = 80\ntip_chord = 0\n", "the trailing edge is swept"),
                ("1.0", "sweep_deg = -80\ntip_chord = 1e4\n", "the trailing edge is swept"),
                ("1e6", "tip_chord = 1e-9\n", "span / the longer chord")):
            job = wing.format(span=span, extra=extra)
            if span == "1e6":  # a planform 1e15 chords long: it used to fail every case as "non-finite"
                job = job.replace("root_chord = 1.0", "root_chord = 1e-9")
            p = run("run", self.write_job(job))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(words, p.stderr)
        self.assertEqual(run("run", self.write_job(wing.format(span="1.0", extra="tip_chord = 0.2\n")),
                             "--quiet").returncode, 0)
        # [reference] within the geometry's bounds (area = 1e-300 printed 300-digit coefficients).
        cone = self.SMALL_JOB + "[reference]\n{}\n"
        for ref, words in (("area = 1e-300", "'area' must lie in [1e-18, 1e+12]"),
                           ("length = 1e300", "'length' must lie in [1e-09, 1e+06]"),
                           ("moment_center = [1.7e308, 0, 0]", "'moment_center' must lie within +-1e12")):
            p = run("run", self.write_job(cone.format(ref)))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(words, p.stderr)
        # Modes with every k = 0 gave no generalized forces and no word of it.
        with tempfile.TemporaryDirectory() as d:
            modes = SOURCE / "jobs" / "modes" / "cantilever-bending.csv"
            job = Path(d) / "job.toml"
            job.write_text(wing.format(span="2.0", extra="count = 2\n").replace("mach = 2.0\n", "mach = 2.0\nk = K\n") +
                           f'[motion]\nrigid = []\nmodes = [{{ name = "bending", file = "{modes}" }}]\n')
            text = job.read_text()
            job.write_text(text.replace("K", "0"))
            p = run("run", str(job))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("modes give the generalized forces of a harmonic motion", p.stderr)
            job.write_text(text.replace("K", "[0, 0.2]"))
            self.assertEqual(run("run", str(job), "--quiet").returncode, 0)
            # A spreadsheet's UTF-8 byte-order mark before the header; an empty mode name.
            bom = Path(d) / "bom.csv"
            bom.write_bytes(b"\xef\xbb\xbf" + modes.read_bytes())
            job.write_text(text.replace("K", "0.2").replace(str(modes), str(bom)))
            p = run("run", str(job), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(len(json.loads(p.stdout)["cases"][0]["gaf"]["modes"]), 1)
            job.write_text(text.replace("K", "0.2").replace('name = "bending"', 'name = ""'))
            p = run("run", str(job))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("a mode's name must not be empty", p.stderr)
            # An STL component named 'base' that faces upstream took the nose out of the solution.
            cone_job = Path(d) / "cone.toml"
            cone_job.write_text('[body]\nkind = "cone"\nhalf_angle_deg = 10\naxial_panels = 6\ncircumferential_panels = 8\n')
            stl = Path(d) / "cone.stl"
            self.assertEqual(run("mesh", str(cone_job), "-o", str(stl)).returncode, 0)
            stl.write_text(stl.read_text().replace("solid nose", "solid NOSE").replace("solid base", "solid nose")
                           .replace("solid NOSE", "solid base"))
            mesh = Path(d) / "mesh.toml"
            mesh.write_text(f'[body]\nkind = "mesh"\nfile = "{stl}"\n[flow]\nmach = 2\n')
            p = run("run", str(mesh))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("its component 'base' does not face downstream", p.stderr)
        # An unknown key is shown cut to 60 characters (one of 100,000 was echoed in full).
        p = run("run", self.write_job(self.SMALL_JOB + "x" * 100000 + " = 1\n"))
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("... (100000 characters)", p.stderr)
        self.assertLess(len(p.stderr), 400)

    def test_a_lifting_surface_says_when_its_layout_does_not_resolve_the_pressure_wave(self):
        # The bodies' bound (lambda dx <= 0.6 across a quad): at k = 50 an AR 4 wing's 16 chordwise
        # quads gave CN -87 - 81i against piston theory's -100i with no message.
        job = ('[body]\nkind = "none"\n[[surface]]\nroot_chord = 1.0\nspan = 2.0\ncount = 2\n'
               '[flow]\nmach = 2.0\nk = [1, 50]\n[motion]\nrigid = ["plunge"]\n')
        p = run("run", self.write_job(job), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        rows = {d["k"]: d["message"] for d in j["derivatives"]}
        self.assertEqual(rows[1.0], "")
        self.assertIn("the phase changes by up to", rows[50.0])
        self.assertIn("more chordwise_panels", [c for c in j["cases"] if c["k"] == 50.0][0]["message"])

    def test_out_of_range_values_are_refused_with_their_bounds(self):
        wing = ('[body]\nkind = "none"\n[[surface]]\nroot_chord = 1\nspan = {}\n[flow]\nmach = [2]\n'
                '[reference]\narea = 1\nlength = 1\n')
        for span in ("1e12", "1e-12"):
            p = run("run", self.write_job(wing.format(span)))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(f":5:8: 'span' = {float(span):g}".replace("1e+12", "1000000000000"), p.stderr)
            self.assertIn("must lie in [1e-9, 1e6]", p.stderr)
        p = run("run", self.write_job('[body]\nkind = "cone"\nhalf_angle_deg = 10\n[flow]\nmach = [2]\ngamma = 1e6\n'))
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn(":6:9: 'gamma' must lie in (1, 5/3]", p.stderr)
        for option, value, why in (("--pivot", "1e308", "--pivot: must lie in [-1e6, 1e6]"),
                                   ("--gamma", "1e308", "--gamma: must lie in (1, 5/3]")):
            p = run("cone", "--mach", "2", "--half-angle", "10", option, value)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(why, p.stderr)
            self.assertEqual(p.stdout, "")
        p = run("inspect", "/nonexistent/r.h5")
        self.assertEqual(p.returncode, 2)
        self.assertIn("/nonexistent/r.h5: no such file", p.stderr)

    def test_job_must_be_a_regular_file(self):
        for path in ["/dev/zero", tempfile.gettempdir()]:
            p = subprocess.run([HYPAN, "run", path], capture_output=True, text=True, timeout=20)
            self.assertEqual(p.returncode, 2, path)
            self.assertIn(f"{path}: the job is not a regular file", p.stderr)
        p = run("run", "/nonexistent/job.toml")
        self.assertEqual(p.returncode, 2)
        self.assertIn("not found", p.stderr)

    def test_mutated_job_files_never_crash_or_hang(self):
        # A fixed-seed fuzz of a small job: lines dropped, duplicated or swapped, values replaced by
        # hostile ones, bytes flipped, the file truncated. Every run must end by itself with a
        # documented exit code (no signal, no internal error), stdout valid JSON when it ran.
        base = ('[body]\nkind = "ogive-cylinder"\nnose_length = 2\ndiameter = 1\ncylinder_length = 1\n'
                'axial_panels = 8\ncircumferential_panels = 8\nsymmetry = "half"\n[flow]\nmach = [2, 6]\n'
                'alpha_deg = [0, 2]\n[reference]\nmoment_center = [1, 0, 0]\n[method]\npressure = "isentropic"\n')
        self.fuzz_job(base, 20261218, 160)

    def test_mutated_surface_jobs_never_crash_or_hang(self):
        # The same fuzz on an isolated-wing job ([body] kind = "none", docs/lifting-surfaces.md).
        base = ('[body]\nkind = "none"\n[[surface]]\nname = "w"\nroot_chord = 1\ntip_chord = 0.4\nspan = 1\n'
                'sweep_deg = 30\ncount = 2\nchordwise_panels = 6\nspanwise_panels = 6\ndeflection_deg = 2\n'
                '[flow]\nmach = [1.3, 6]\nalpha_deg = [0, 4]\n[reference]\nmoment_center = [0.5, 0, 0]\n')
        self.fuzz_job(base, 20261224, fuzz_trials(80))

    def test_mutated_tandem_surface_jobs_never_crash_or_hang(self):
        # Two tables one behind another (a deflected canard ahead of a tail), with pitch and plunge.
        base = ('[body]\nkind = "none"\n[[surface]]\nname = "c"\nroot_chord = 0.5\nspan = 0.4\ncount = 2\n'
                'deflection_deg = 3\nchordwise_panels = 5\nspanwise_panels = 5\n[[surface]]\nname = "t"\n'
                'root_chord = 0.6\ntip_chord = 0.3\nspan = 0.7\nx_root_le = 1\ncount = 2\nchordwise_panels = 5\n'
                'spanwise_panels = 5\n[flow]\nmach = [1.6, 6]\nalpha_deg = [0, 4]\nk = 0.1\n'
                '[motion]\nrigid = ["pitch", "plunge"]\n')
        self.fuzz_job(base, 20261227, fuzz_trials(30))

    def test_mutated_finned_body_jobs_never_crash_or_hang(self):
        # Four fins on a cone-cylinder's cylinder, with pitch and plunge: the body and its fins.
        base = ('[body]\nkind = "cone-cylinder"\nnose_length = 2\ndiameter = 1\ncylinder_length = 3\n'
                'axial_panels = 12\ncircumferential_panels = 8\n[[surface]]\nname = "f"\nroot_chord = 1\n'
                'tip_chord = 0.5\nspan = 0.6\nx_root_le = 3.8\ncount = 4\nchordwise_panels = 4\n'
                'spanwise_panels = 4\n[flow]\nmach = [1.6, 4]\nalpha_deg = [0, 4]\nk = 0.1\n'
                '[motion]\nrigid = ["pitch", "plunge"]\n')
        self.fuzz_job(base, 20261228, fuzz_trials(30))

    def test_mutated_rolling_and_two_plane_finned_jobs_never_crash_or_hang(self):
        # A rolling pair deflected as a roll control on a full body; a canard pair deflected alike
        # ahead of a cruciform tail (two planes) on it, with yaw.
        body = ('[body]\nkind = "cone-cylinder"\nnose_length = 2\ndiameter = 1\ncylinder_length = 3\n'
                'axial_panels = 12\ncircumferential_panels = 8\n')
        flow = '[flow]\nmach = [1.6, 4]\nalpha_deg = [0, 4]\nk = 0.1\n'
        rolling = (body + '[[surface]]\nname = "f"\nroot_chord = 1\ntip_chord = 0.5\nspan = 0.6\nx_root_le = 3.8\n'
                   'count = 2\ndeflection_deg = 3\nchordwise_panels = 4\nspanwise_panels = 4\n' + flow
                   + '[motion]\nrigid = ["pitch", "roll"]\n')
        self.fuzz_job(rolling, 20261229, fuzz_trials(30))
        planes = (body + '[[surface]]\nname = "c"\nroot_chord = 0.5\nspan = 0.3\nx_root_le = 2.5\ncount = 2\n'
                  'deflection_deg = 2\ndeflection_mode = "pitch"\nchordwise_panels = 4\nspanwise_panels = 4\n'
                  '[[surface]]\nname = "t"\nroot_chord = 1\ntip_chord = 0.5\nspan = 0.6\nx_root_le = 3.8\n'
                  'count = 4\nchordwise_panels = 4\nspanwise_panels = 4\n' + flow
                  + 'beta_deg = [0, 2]\n[motion]\nrigid = ["pitch", "yaw"]\n')
        self.fuzz_job(planes, 20261230, fuzz_trials(30))

    def test_mutated_cruciform_jobs_and_surface_mode_files_never_crash_or_hang(self):
        import random
        base = ('[body]\nkind = "none"\n[[surface]]\nname = "f"\nroot_chord = 1\ntip_chord = 0.5\nspan = 0.7\n'
                'count = 4\nroll_deg = 45\nchordwise_panels = 6\nspanwise_panels = 6\n'
                '[flow]\nmach = [1.6, 6]\nalpha_deg = [0, 4]\nbeta_deg = 2\nk = 0.1\n'
                '[motion]\nrigid = ["pitch", "yaw"]\n')
        self.fuzz_job(base, 20261225, fuzz_trials(30))
        # A surface's mode file with hostile numbers, rows dropped or cut: an answer or exit 2.
        hostile = ["nan", "inf", "-inf", "1e308", "-1e308", "1e-320", "0", "x", "", "1,2"]
        rows = [f"{x},{y},0,0,0,{y * y}" for x in (0, 0.5, 1) for y in (-1, -0.5, 0, 0.5, 1)]
        rng = random.Random(20261226)
        with tempfile.TemporaryDirectory() as d:
            job = Path(d) / "w.toml"
            job.write_text('[body]\nkind = "none"\n[[surface]]\nroot_chord = 1\nspan = 1\ncount = 2\n'
                           'chordwise_panels = 4\nspanwise_panels = 4\n[flow]\nmach = 2\nalpha_deg = 2\nk = 0.2\n'
                           '[motion]\nrigid = []\nmodes = [{name = "m", file = "m.csv"}]\n')
            for trial in range(fuzz_trials(40)):
                lines = ["x,y,z,dx,dy,dz"] + rows
                for _ in range(rng.randint(1, 3)):
                    i = rng.randrange(len(lines))
                    fields = lines[i].split(",")
                    op = rng.randrange(3)
                    if op == 0:
                        fields[rng.randrange(len(fields))] = rng.choice(hostile)
                        lines[i] = ",".join(fields)
                    elif op == 1:
                        del lines[i]
                    else:
                        lines.insert(i, lines[i])
                text = "\n".join(lines) + "\n"
                if rng.random() < 0.1:
                    text = text[:rng.randrange(len(text))]
                (Path(d) / "m.csv").write_text(text)
                p = run("run", str(job), "--json")
                self.assertIn(p.returncode, (0, 2, 4), f"trial {trial}: {text!r}\n{p.stderr}")
                if p.returncode in (0, 4):
                    json.loads(p.stdout)
                else:
                    self.assertIn("m.csv", p.stderr, f"trial {trial}: {text!r}")

    def fuzz_job(self, base, seed, trials):
        import random
        hostile = ['0', '-1', '1e308', '-1e308', 'nan', 'inf', '1e-320', 'true', '"x"', '[]', '{}', '[1, "a"]',
                   '{start = 0, stop = 1e9, step = 1e-9}', '{start = 1, stop = 0, count = 3}', '""', '3.5', '100001']
        rng = random.Random(seed)
        for trial in range(trials):
            lines = base.splitlines()
            for _ in range(rng.randint(1, 3)):
                i = rng.randrange(len(lines))
                op = rng.randrange(5)
                if op == 0:
                    del lines[i]
                elif op == 1:
                    lines.insert(i, lines[i])
                elif op == 2 and "=" in lines[i]:
                    lines[i] = lines[i].split("=")[0] + "= " + rng.choice(hostile)
                elif op == 3:
                    j = rng.randrange(len(lines))
                    lines[i], lines[j] = lines[j], lines[i]
                elif lines[i]:
                    k = rng.randrange(len(lines[i]))
                    lines[i] = lines[i][:k] + chr(rng.choice([0, 7, 34, 61, 91, 93, 255, 0x2603])) + lines[i][k + 1:]
            text = "\n".join(lines) + "\n"
            if rng.random() < 0.1:
                text = text[:rng.randrange(len(text))]
            name = self.write_job(text)
            p = run("run", name, "--json")
            self.assertIn(p.returncode, (0, 2, 3, 4), f"trial {trial}: {text!r}\n{p.stderr}")
            if p.returncode in (0, 4):
                json.loads(p.stdout)
            else:
                self.assertEqual(p.stdout, "", f"trial {trial}")

    def test_mutated_mesh_files_never_crash_or_hang(self):
        # A fixed-seed fuzz of a small closed Cart3D body: counts, indices and coordinates replaced
        # by hostile values, lines dropped or duplicated, bytes flipped, the file truncated.
        import random
        base = cone_tri(math.degrees(math.atan(0.2)), 1.5, 3, 8)
        hostile = ["0", "-1", "nan", "inf", "1e308", "-1e308", "4294967297", "999999999999", "x", "", "1e-320"]
        rng = random.Random(20261222)
        with tempfile.TemporaryDirectory() as d:
            tri, job = Path(d) / "body.tri", Path(d) / "job.toml"
            job.write_text(f'[body]\nkind = "mesh"\nfile = "{tri}"\n[reference]\narea = 0.28\nlength = 1.5\n'
                           '[flow]\nmach = 2\nalpha_deg = 2\n')
            for trial in range(fuzz_trials(120)):
                lines = base.splitlines()
                for _ in range(rng.randint(1, 3)):
                    i = rng.randrange(len(lines))
                    op = rng.randrange(4)
                    if op == 0:
                        words = lines[i].split()
                        words[rng.randrange(len(words))] = rng.choice(hostile)
                        lines[i] = " ".join(words)
                    elif op == 1:
                        del lines[i]
                    elif op == 2:
                        lines.insert(i, lines[i])
                    elif lines[i]:
                        k = rng.randrange(len(lines[i]))
                        lines[i] = lines[i][:k] + chr(rng.choice([0, 10, 45, 46, 101, 255])) + lines[i][k + 1:]
                text = "\n".join(lines) + "\n"
                if rng.random() < 0.1:
                    text = text[:rng.randrange(len(text))]
                tri.write_text(text)
                for cmd in (["mesh", str(job), "--json"], ["run", str(job), "--json"]):
                    p = run(*cmd)
                    self.assertIn(p.returncode, (0, 2, 3, 4), f"trial {trial} {cmd[0]}: {text!r}\n{p.stderr}")
                    if p.returncode in (0, 4):
                        json.loads(p.stdout)

    def test_mutated_result_files_never_crash_inspect_or_resume(self):
        # A fixed-seed fuzz of a result file: bytes overwritten at random places, or truncated.
        # inspect must read it or refuse it (exit 2); --resume onto it must refuse it or redo the work.
        import random
        name = self.write_job(self.SMALL_JOB)
        rng = random.Random(20261223)
        with tempfile.TemporaryDirectory() as d:
            good = Path(d) / "good.h5"
            self.assertEqual(run("run", name, "--out", str(good), "--quiet").returncode, 0)
            data = good.read_bytes()
            bad = Path(d) / "bad.h5"
            for trial in range(fuzz_trials(60)):
                b = bytearray(data)
                if rng.random() < 0.2:
                    b = b[:rng.randrange(len(b))]
                else:
                    for _ in range(rng.randint(1, 8)):
                        i = rng.randrange(len(b))
                        b[i:i + 4] = bytes(rng.randrange(256) for _ in range(4))[:len(b) - i]
                bad.write_bytes(bytes(b))
                p = run("inspect", str(bad), *(["--json"] if trial % 2 else []))
                self.assertIn(p.returncode, (0, 2), f"trial {trial} inspect\n{p.stderr[-2000:]}")
                if p.returncode == 0 and trial % 2:
                    json.loads(p.stdout)
                if trial % 4 == 0:
                    p = run("run", name, "--out", str(bad), "--resume", "--quiet")
                    self.assertIn(p.returncode, (0, 2), f"trial {trial} resume\n{p.stderr[-2000:]}")

    def test_bad_parts_are_recomputed_not_merged(self):
        import h5py
        job = ('[body]\nkind = "cone"\nhalf_angle_deg = ANGLE\naxial_panels = 8\ncircumferential_panels = 8\n'
               'symmetry = "half"\n[flow]\nmach = [2, 3, 4, 5, 6, 7]\nalpha_deg = ALPHA\n')
        name = self.write_job(job.replace("ALPHA", "[0, 2]").replace("ANGLE", "10"))
        other = self.write_job(job.replace("ALPHA", "[0]").replace("ANGLE", "10"))
        same_axes = self.write_job(job.replace("ALPHA", "[0, 2]").replace("ANGLE", "12"))
        with tempfile.TemporaryDirectory() as d:
            ref, out = Path(d) / "ref.h5", Path(d) / "out.h5"
            foreign, twin = Path(d) / "foreign.h5", Path(d) / "twin.h5"
            self.assertEqual(run("run", name, "--out", str(ref), "--quiet").returncode, 0)
            # half the groups as parts (a job-array slice), then one corrupt, one from a job with other
            # cases, one from a job with the same cases on another body (only its job digest differs)
            self.assertEqual(run("run", name, "--out", str(out), "--shard", "0/2", "--quiet").returncode, 0)
            self.assertEqual(run("run", other, "--out", str(foreign), "--shard", "0/2", "--quiet").returncode, 0)
            self.assertEqual(run("run", same_axes, "--out", str(twin), "--shard", "0/2", "--quiet").returncode, 0)
            parts = sorted((Path(str(out) + ".parts")).glob("group_*.h5"))
            self.assertEqual(len(parts), 3)
            parts[0].write_bytes(b"\x89HDF\r\n\x1a\n" + bytes(200))  # an HDF5 signature and nothing else
            parts[1].write_bytes((Path(str(foreign) + ".parts") / parts[1].name).read_bytes())  # 1 case, not 2
            parts[2].write_bytes((Path(str(twin) + ".parts") / parts[2].name).read_bytes())
            p = run("run", name, "--out", str(out), "--resume")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(p.stderr.count("cannot be used"), 3, p.stderr)
            self.assertIn("another job, or another version of hypan, wrote it (its job digest differs)", p.stderr)
            with h5py.File(ref) as a, h5py.File(out) as b:
                self.assertEqual(b["meta"].attrs["complete"], "true")
                self.assertEqual(a["cases"][...].tolist(), b["cases"][...].tolist())

    def test_too_large_a_problem_is_refused_before_the_work(self):
        body = '[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 7\n'
        # over the memory limit: refused with the estimate and the limit, exit 2, nothing on stdout
        p = run("run", self.write_job(body + 'axial_panels = 60\ncircumferential_panels = 24\n[flow]\nmach = 2\n'
                                             '[method]\nmax_memory_gb = 0.001\n'), "--json")
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertEqual(p.stdout, "")
        self.assertIn("GB", p.stderr)
        self.assertIn("max_memory_gb", p.stderr)
        # beyond any machine: refused at the key's line at once
        name = self.write_job(body + 'axial_panels = 100000\ncircumferential_panels = 32\n[flow]\nmach = 2\n')
        p = run("run", name)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn(f"{name}:6:", p.stderr)
        self.assertIn("triangles", p.stderr)

    def test_small_input_messages(self):
        name = self.write_job(self.SMALL_JOB.replace("axial_panels = 6", "axial_panels = true"))
        p = run("mesh", name)
        self.assertEqual(p.returncode, 2)
        self.assertIn(f"{name}:3:", p.stderr)
        self.assertIn("'axial_panels' must be an integer", p.stderr)
        for mach in ["1e154", "1e300"]:
            p = run("cone", "--mach", mach, "--half-angle", "10")
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("--mach", p.stderr)
            self.assertNotIn("detachment", p.stderr)

    def test_panel_models_refuse_a_mach_number_beyond_their_range(self):
        # Beyond M 50 the unified model loses precision (CN 1e18 at M 1e6 once came out "ok"):
        # refused at the key's line, in [flow] and in [[case]]; the exact cone model goes further.
        for text, line in [(self.SMALL_JOB.replace("mach = [2]", "mach = [2, 60]"), 6),
                           ('[body]\nhalf_angle_deg = 10\naxial_panels = 6\ncircumferential_panels = 8\n'
                            '[[case]]\nmach = 1e300\n', 6)]:
            name = self.write_job(text)
            p = run("run", name)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(f"{name}:{line}:", p.stderr)
            self.assertIn("<= 50", p.stderr)
        p = run("run", self.write_job(self.SMALL_JOB.replace("mach = [2]", "mach = [60]") +
                                      '[method]\nmodel = "cone-exact"\n'), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_half_body_mesh_summary_counts_what_is_stored(self):
        name = self.write_job(self.SMALL_JOB + '')
        full = json.loads(run("mesh", name, "--json").stdout)
        half_name = self.write_job(self.SMALL_JOB.replace("[flow]", 'symmetry = "half"\n[flow]'))
        half = json.loads(run("mesh", half_name, "--json").stdout)
        self.assertTrue(half["mirror_y"])
        self.assertEqual(half["panels"], full["panels"])
        self.assertEqual(2 * half["stored_panels"], full["stored_panels"])
        self.assertEqual(sum(half["components"].values()), half["stored_panels"])
        p = run("mesh", half_name)
        self.assertIn(f"{full['panels']} ({half['stored_panels']} stored", p.stdout)
        with tempfile.TemporaryDirectory() as d:
            p = run("mesh", half_name, "-o", str(Path(d) / "h.vtp"))
            self.assertIn(f"wrote {half['stored_panels']} panels", p.stderr)

    def test_run_warns_of_reoriented_mesh_normals_as_mesh_does(self):
        # A Cart3D cone (open base) with one triangle wound the wrong way.
        with tempfile.TemporaryDirectory() as d:
            tri = Path(d) / "cone.tri"
            tri.write_text(cone_tri(10, 2.0, 4, 12, closed=False, flip=5))
            job = Path(d) / "job.toml"
            job.write_text(f'[body]\nkind = "mesh"\nfile = "{tri}"\nbase = "open"\n[reference]\narea = 0.3\nlength = 2\n'
                           '[flow]\nmach = 2\nalpha_deg = 2\n')
            mesh = run("mesh", str(job))
            self.assertIn("re-oriented 1 triangles", mesh.stderr)
            p = run("run", str(job), "--json")
            self.assertIn("re-oriented 1 triangles", p.stderr)
            self.assertIn("re-oriented 1 triangles", " ".join(json.loads(p.stdout)["warnings"]))
            p = run("run", str(job), "--out", str(Path(d) / "r.h5"), "--quiet")
            self.assertIn("re-oriented 1 triangles", p.stderr)

    def test_parts_folder_cut_short_before_its_job_copy_is_reused(self):
        # A full disk while the parts folder's job.toml was written left a folder without it.
        name = self.write_job(self.SMALL_JOB)
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "r.h5"
            parts = Path(str(out) + ".parts")
            parts.mkdir()
            (parts / "job.toml.tmp.999999").write_text("[bo")
            p = run("run", name, "--out", str(out))
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertTrue(out.exists())
            self.assertFalse(parts.exists())
            # parts with no job to check them against are not merged blindly
            parts.mkdir()
            (parts / "group_0000.h5").write_bytes(b"x")
            p = run("run", name, "--out", str(Path(d) / "r.h5"), "--resume")
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("delete the folder", p.stderr)

    @unittest.skipUnless(hasattr(os, "geteuid") and os.geteuid() == 0, "needs root to mount a small tmpfs")
    def test_a_full_disk_is_named_as_such(self):
        name = self.write_job(self.SMALL_JOB)
        with tempfile.TemporaryDirectory() as d:
            if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=24k", "tmpfs", d], capture_output=True).returncode:
                self.skipTest("cannot mount a tmpfs here")
            try:
                p = run("run", name, "--out", str(Path(d) / "r.h5"))
                self.assertNotEqual(p.returncode, 0)
                self.assertIn("No space left on device", p.stderr)
                self.assertNotIn("Traceback", p.stderr)
            finally:
                subprocess.run(["umount", d])

    FRUSTUM = ('[body]\nkind = "frustum"\nhalf_angle_deg = 10\nnose_radius_ratio = RATIO\naxial_panels = 24\n'
               'circumferential_panels = 24\nsymmetry = "half"\n[flow]\nmach = MACH\nk = [0.05]\n'
               '[motion]\nrigid = ["pitch", "plunge"]\n')

    def test_blunt_faces_run_at_every_mach_number_with_the_defaults(self):
        # The flat face of a frustum faces the stream beyond any cone's detachment: Newtonian, and
        # said so; with blunt_faces = "none" it fails as superinclined, as before.
        job = self.FRUSTUM.replace("RATIO", "0.2").replace("MACH", "[1.5, 4, 20]")
        p = run("run", self.write_job(job), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = json.loads(p.stdout)["derivatives"]
        self.assertEqual([r["status"] for r in rows], ["ok"] * 3)
        for r in rows:
            self.assertEqual(r["method"]["blunt_faces"], "modified-newtonian")
            self.assertIn("beyond the cone detachment", r["method_reasons"]["blunt_faces"])
            self.assertTrue(math.isfinite(r["Cmq_plus_Cmalphadot"]))
        with tempfile.TemporaryDirectory() as d:  # the .vtp shows which panels are Newtonian
            vtp = Path(d) / "cp.vtp"
            self.assertEqual(run("run", self.write_job(job), "--cp", str(vtp)).returncode, 0)
            arrays = {a.get("Name"): a.text.split() for a in ET.parse(vtp).iter("DataArray") if a.get("Name")}
            flags = [float(x) for x in arrays["Newtonian M=4"]]
            normal_x = [float(x) for x in arrays["normal"][0::3]]
            self.assertGreater(sum(flags), 0)
            self.assertEqual(flags, [1.0 if nx < -0.999 else 0.0 for nx in normal_x])  # exactly the flat face
        p = run("run", self.write_job(job + '[method]\nblunt_faces = "none"\n'), "--json")
        self.assertEqual(p.returncode, 4, p.stderr)
        self.assertIn("superinclined", json.loads(p.stdout)["derivatives"][0]["message"])

    def test_blunted_ogive_approaches_the_sharp_ogive_as_the_cap_shrinks(self):
        # A 3+4-caliber ogive-cylinder with a cap of 1 % of the diameter: the whole cap is Newtonian
        # (spherical_cap = "newtonian", the default), so the automatic choices are the sharp body's
        # and CN_alpha is within 1 % of it (the cap's frontal area is 4e-4 of the base's). With
        # spherical_cap = "unified" the cap's steep panels below detachment stay in the linear
        # chain and decide the choices: said so, and CN_alpha at M 3 leaves the sharp body by 8 %.
        body = ('diameter = 1\nnose_length = 3\ncylinder_length = 4\naxial_panels = 50\ncircumferential_panels = 32\n'
                'symmetry = "half"\n[flow]\nmach = [2, 3, 6]\n')
        def rows(kind, method=""):
            p = run("run", self.write_job(f'[body]\nkind = {kind}\n' + body + method), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            return json.loads(p.stdout)["derivatives"]
        sharp = rows('"ogive-cylinder"')
        blunt = rows('"blunted-ogive"\nnose_radius = 0.01')
        for s, b in zip(sharp, blunt):
            self.assertAlmostEqual(b["CN_alpha"] / s["CN_alpha"], 1, delta=0.01, msg=f"M {s['mach']}")
            for key in ("steady_euler", "influence_mach"):
                self.assertEqual(b["method"][key], s["method"][key], f"M {s['mach']}")
            self.assertIn("on the spherical cap", b["method_reasons"]["blunt_faces"])
        old = rows('"blunted-ogive"\nnose_radius = 0.01', '[method]\nspherical_cap = "unified"\n')
        self.assertNotIn("spherical cap", old[1]["method_reasons"]["blunt_faces"])
        self.assertGreater(abs(old[1]["CN_alpha"] / sharp[1]["CN_alpha"] - 1), 0.03)

    def test_flight_condition_adds_skin_friction_and_splits_ca(self):
        # docs/viscous.md: with a Reynolds number the case rows split CA into pressure, friction
        # and base parts that sum to CA; the pressure part is the inviscid run's; an imported
        # closed .tri cone carries the parametric cone's friction (running lengths from the mesh);
        # with an altitude the Reynolds number follows the Mach number (Re = rho a M L / mu).
        import h5py
        flow = '[flow]\nmach = [2, 4]\nalpha_deg = [0, 3]\n'
        cone = '[body]\nhalf_angle_deg = 10\naxial_panels = 24\ncircumferential_panels = 24\n'
        def cases(job, *extra):
            p = run("run", self.write_job(job), "--json", *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            return json.loads(p.stdout)
        inviscid = cases(cone + flow)
        viscous = cases(cone + flow + 'reynolds_number = 1e7\n')
        for a, b in zip(inviscid["cases"], viscous["cases"]):
            self.assertEqual(a["CA_friction"], 0)
            self.assertGreater(b["CA_friction"], 0.01)
            self.assertAlmostEqual(b["CA_pressure"] + b["CA_friction"] + b["CA_base"], b["CA"], places=12)
            self.assertAlmostEqual(b["CA_pressure"], a["CA"], places=10)
        # The base: Fleeman's base drag 0.25/M by default with a flight condition (on the inscribed
        # 24-gon, 0.9886 of the reference circle), none when asked for or inviscid.
        forebody = cases(cone + flow + 'reynolds_number = 1e7\n[method]\nbase_pressure = "none"\n')
        for a, b, c in zip(inviscid["cases"], viscous["cases"], forebody["cases"]):
            self.assertEqual(a["CA_base"], 0)
            self.assertEqual(c["CA_base"], 0)
            self.assertAlmostEqual(b["CA_base"] / (0.25 / b["mach"]), 0.9886, delta=1e-3)
            self.assertAlmostEqual(c["CA"], b["CA"] - b["CA_base"], places=12)
        d = viscous["derivatives"][0]
        self.assertEqual(d["method"]["base_pressure"], "correlation")
        self.assertEqual(float(d["method"]["base_cp"]), -0.125)
        self.assertNotIn("base_pressure", forebody["derivatives"][0]["method"])
        # A given base Cp below the vacuum limit (-0.0893 at M 4) is said with the case.
        low = cases(cone + flow + '[method]\nbase_pressure = -0.1\n')["cases"]
        self.assertEqual(["below the vacuum limit" in c["message"] for c in low], [False, False, True, True])
        self.assertIn("reynolds_number", d["method"])
        self.assertRegex(d["method_reasons"]["edge_total_pressure"], r"shock of the (9\.9|10\.0)\d deg cone")
        self.assertGreater(d["CN_alpha"], inviscid["derivatives"][0]["CN_alpha"])
        # The displacement body (opt-in): recorded with its reason; the friction stays the body's.
        thick = cases(cone + flow + 'reynolds_number = 1e7\n[method]\ndisplacement = "effective-body"\n')
        t = thick["derivatives"][0]
        self.assertEqual(t["method"]["displacement"], "effective-body")
        self.assertIn("displacement thickness", t["method_reasons"]["displacement"])
        self.assertNotIn("displacement", d["method"])
        for a, b in zip(viscous["cases"], thick["cases"]):
            self.assertEqual(b["status"], "ok", b)
            self.assertAlmostEqual(b["CA_friction"] / a["CA_friction"], 1, delta=0.02, msg=b)
        with tempfile.TemporaryDirectory() as t:
            tri = Path(t) / "cone.tri"
            tri.write_text(cone_tri(10, 1.0, 24, 24))
            ref = f'[reference]\narea = {math.pi * math.tan(math.radians(10)) ** 2}\nlength = 1\n'
            imported = cases(f'[body]\nkind = "mesh"\nfile = "{tri}"\n' + ref + flow + 'reynolds_number = 1e7\n')
            for a, b in zip(viscous["cases"], imported["cases"]):
                self.assertAlmostEqual(b["CA_friction"] / a["CA_friction"], 1, delta=0.02, msg=b)
            out = Path(t) / "r.h5"
            cases(cone + flow + 'reynolds_number = 1e7\n', "--out", str(out))
            with h5py.File(out, "r") as f:
                rows = f["cases"][:]
                for key in ("CA_pressure", "CA_friction", "CA_base"):
                    self.assertIn(key, rows.dtype.names)
                self.assertTrue((abs(rows["CA_pressure"] + rows["CA_friction"] + rows["CA_base"] - rows["CA"]) < 1e-12).all())
        alt = cases(cone + flow + 'altitude_m = 20000\nreference_length_m = 2\n')["derivatives"]
        re2, re4 = (float(r["method"]["reynolds_number"]) for r in alt)
        self.assertAlmostEqual(re4 / re2, 2, places=4)
        # 20 km: rho 0.08891 kg/m3, a 295.07 m/s, mu 1.4216e-5 Pa s (1976 standard atmosphere).
        self.assertAlmostEqual(re2 / (0.08891 * 295.07 * 2 * 2 / 1.4216e-5), 1, delta=1e-3)
        p = run("run", self.write_job(cone + flow + 'reynolds_number = 1e7\ntransition = [1e5, 1e6]\n'), "--json")
        self.assertEqual(p.returncode, 2)
        self.assertIn("one value", p.stderr)
        # 85 km, a 1 cm body: Re of order 10, no thin boundary layer; the cases fail with the reason.
        p = run("run", self.write_job(cone + flow + 'altitude_m = 85000\nreference_length_m = 0.01\n'), "--json")
        self.assertEqual(p.returncode, 4, p.stderr)
        for c in json.loads(p.stdout)["cases"]:
            self.assertEqual(c["status"], "failed")
            self.assertIn("boundary layer is not thin", c["message"])

    def test_a_flight_condition_adds_the_viscous_crossflow_at_incidence(self):
        # docs/viscous.md, "Viscous crossflow": with a flight condition (crossflow = "auto") the
        # case rows carry Jorgensen's crossflow in CN and Cm, split out as CN_crossflow and
        # Cm_crossflow (JSON and HDF5); nothing at zero incidence and no change to the derivatives;
        # "none" leaves it out; "jorgensen" adds it without a flight condition; lifting surfaces
        # alone refuse it.
        import h5py
        body = ('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 7\n'
                'axial_panels = 40\ncircumferential_panels = 12\nsymmetry = "half"\n'
                '[reference]\narea = 0.7853981633974483\nlength = 1\nmoment_center = [0, 0, 0]\n'
                '[flow]\nmach = 2\nalpha_deg = [0, 10, 25]\n')
        def cases(job, *extra):
            p = run("run", self.write_job(job), "--json", *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            return json.loads(p.stdout)
        inviscid = cases(body)
        viscous = cases(body + 'reynolds_number = 1e6\n')
        without = cases(body + 'reynolds_number = 1e6\n[method]\ncrossflow = "none"\n')
        alone = cases(body + '[method]\ncrossflow = "jorgensen"\n')
        d = viscous["derivatives"][0]
        self.assertEqual(d["method"]["crossflow"], "jorgensen")
        self.assertRegex(d["method_reasons"]["crossflow"], r"fineness 10 \(length 10, diameter 1\)")
        self.assertNotIn("crossflow", inviscid["derivatives"][0]["method"])
        self.assertNotIn("crossflow", without["derivatives"][0]["method"])
        self.assertAlmostEqual(d["CN_alpha"], without["derivatives"][0]["CN_alpha"], places=12)
        for a, v, w, j in zip(inviscid["cases"], viscous["cases"], without["cases"], alone["cases"]):
            self.assertEqual(a["CN_crossflow"], 0)
            self.assertEqual(w["CN_crossflow"], 0)
            self.assertAlmostEqual(v["CN"] - v["CN_crossflow"], w["CN"], places=12)
            self.assertAlmostEqual(v["Cm"] - v["Cm_crossflow"], w["Cm"], places=12)
            self.assertAlmostEqual(j["CN"] - j["CN_crossflow"], a["CN"], places=12)
            self.assertAlmostEqual(j["CN_crossflow"], v["CN_crossflow"], places=12)
            if v["alpha_deg"] == 0:
                self.assertEqual(v["CN_crossflow"], 0)
                continue
            # sin^2(alpha): the 25 deg force over the 10 deg one, with the factor at each M sin(alpha)
            self.assertGreater(v["CN_crossflow"], 0.5 * v["CN"] if v["alpha_deg"] == 25 else 0.2 * v["CN"])
            # at the planform's centroid: between the nose's end and the body's
            self.assertTrue(3 < -v["Cm_crossflow"] / v["CN_crossflow"] < 7, v)
        self.assertEqual(["20 deg to which it is validated" in c["message"] for c in viscous["cases"]],
                         [False, False, True])
        with tempfile.TemporaryDirectory() as t:
            out = Path(t) / "r.h5"
            cases(body + 'reynolds_number = 1e6\n', "--out", str(out))
            with h5py.File(out, "r") as f:
                rows = f["cases"][:]
                for got, want in zip(rows["CN_crossflow"], [c["CN_crossflow"] for c in viscous["cases"]]):
                    self.assertAlmostEqual(got, want, places=12)
                self.assertIn("Cm_crossflow", rows.dtype.names)
        wing = '[body]\nkind = "none"\n[[surface]]\nroot_chord = 1\nspan = 1\n[flow]\nmach = 2\n'
        p = run("run", self.write_job(wing + '[method]\ncrossflow = "jorgensen"\n'), "--json")
        self.assertEqual(p.returncode, 2)
        self.assertIn("crossflow", p.stderr)
        p = run("run", self.write_job(body + '[method]\ncrossflow = "allen"\n'), "--json")
        self.assertEqual(p.returncode, 2)
        self.assertIn("crossflow", p.stderr)

    def test_pressures_beyond_a_normal_shocks_stagnation_are_held_at_it(self):
        # docs/reliability.md, "Large incidence at high Mach numbers": at M 20 and 20 deg the
        # isentropic rule on the cylinder gives Cp of about 20, above the 1.8374 behind a normal
        # shock: those panels are held at it and the case says so; beyond M sin(incidence) = 1.66
        # (the validated range) the case says that too; at M 4 (0.69 and 1.37) nothing is said.
        job = ('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 7\n'
               'axial_panels = 40\ncircumferential_panels = 12\nsymmetry = "half"\n'
               '[flow]\nmach = [4, 20]\nalpha_deg = [10, 20]\n')
        with tempfile.TemporaryDirectory() as t:
            p = run("run", self.write_job(job), "--json", "--cp", str(Path(t) / "cp.vtp"))
            vtp = (Path(t) / "cp.vtp").read_text()
        self.assertEqual(p.returncode, 0, p.stderr)
        cases = {(c["mach"], c["alpha_deg"]): c for c in json.loads(p.stdout)["cases"]}
        held = cases[(20, 20)]
        self.assertEqual(held["status"], "ok")
        self.assertRegex(held["message"], r"\d+ panels above the stagnation pressure behind a normal shock, which no "
                                          r"steady flow passes \(up to Cp = \d+\.?\d*\), held at it, Cp = 1\.8374")
        self.assertIn("M sin(incidence) = 6.84, beyond the 1.66", held["message"])
        self.assertNotIn("stagnation", cases[(20, 10)]["message"])
        self.assertIn("M sin(incidence) = 3.47, beyond the 1.66", cases[(20, 10)]["message"])
        for key in ((4, 10), (4, 20)):
            self.assertNotIn("M sin(incidence)", cases[key]["message"])
        values = re.search(r'Name="Cp M=20 alpha=20 beta=0"[^>]*>(.*?)</DataArray>', vtp, re.S).group(1).split()
        self.assertAlmostEqual(max(float(v) for v in values), 1.8374, delta=1e-4)

    def test_flight_condition_sweeps_like_a_body_parameter(self):
        # altitude_m (or reynolds_number) as a list: every value runs the whole [flow], its rows
        # tagged "flight" in the JSON and flight_<key> in HDF5; each value's rows are the run of
        # that value alone; an interrupted sweep resumes.
        import h5py
        cone = ('[body]\nhalf_angle_deg = 10\naxial_panels = 12\ncircumferential_panels = 12\nsymmetry = "half"\n'
                '[flow]\nmach = [2, 4]\nalpha_deg = [0, 3]\nreference_length_m = 1\n')
        p = run("run", self.write_job(cone + 'altitude_m = [10000, 20000]\n'), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        j = json.loads(p.stdout)
        self.assertEqual([c["flight"]["altitude_m"] for c in j["cases"]], [10000.0] * 4 + [20000.0] * 4)
        self.assertNotIn("body", j["cases"][0])
        alone = json.loads(run("run", self.write_job(cone + 'altitude_m = 20000\n'), "--json").stdout)
        for a, b in zip(alone["cases"], j["cases"][4:]):
            self.assertEqual(a["CA_friction"], b["CA_friction"])
        self.assertLess(j["cases"][0]["CA_friction"], j["cases"][4]["CA_friction"])  # thinner air, lower Re
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "r.h5"
            p = run("run", self.write_job(cone + 'altitude_m = [10000, 20000]\n'), "--out", str(out))
            self.assertEqual(p.returncode, 0, p.stderr)
            with h5py.File(out, "r") as f:
                self.assertEqual(list(f["cases"]["flight_altitude_m"]), [10000.0] * 4 + [20000.0] * 4)
                self.assertEqual(list(f["derivatives"]["flight_altitude_m"]), [10000.0, 10000.0, 20000.0, 20000.0])
        # A trajectory: [[case]] tables with their own altitude give the same rows as the sweep.
        traj = cone.replace("mach = [2, 4]\nalpha_deg = [0, 3]\n", "") + \
            "[[case]]\nmach = 4\nalpha_deg = 3\naltitude_m = 20000\n[[case]]\nmach = 2\naltitude_m = 10000\n"
        p = run("run", self.write_job(traj), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        t = json.loads(p.stdout)["cases"]
        self.assertEqual([(c["mach"], c["flight"]["altitude_m"]) for c in t], [(4.0, 20000.0), (2.0, 10000.0)])
        self.assertEqual(t[0]["CA_friction"], j["cases"][7]["CA_friction"])
        self.assertEqual(t[1]["CA_friction"], j["cases"][0]["CA_friction"])

    def test_frustum_damping_approaches_the_exact_sharp_cone_as_the_face_shrinks(self):
        # Bluntness 0.02: the frustum is a sharp cone but for its apex, 0.0204 of the length
        # upstream of the face. With the sharp cone's references (its length 1.0204, its base area)
        # and pivot, the damping must approach the exact cone theory's (Brong-type; docs/cone-rate.md):
        # within 10 % (issue target); the unified model's sharp cone is itself within 3 %.
        ratio, tan = 0.02, math.tan(math.radians(10))
        apex = ratio / (1 - ratio)  # the virtual apex ahead of the face, per unit frustum length
        length, rb = 1 + apex, tan / (1 - ratio)
        job = (self.FRUSTUM.replace("RATIO", str(ratio)).replace("MACH", "[2, 4, 10]") +
               f'[reference]\narea = {math.pi * rb * rb}\nlength = {length}\nmoment_center = [0.6, 0, 0]\n')
        p = run("run", self.write_job(job), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        for r in json.loads(p.stdout)["derivatives"]:
            e = json.loads(run("cone", "--mach", str(r["mach"]), "--half-angle", "10", "--pivot",
                               str((0.6 + apex) / length), "--json").stdout)
            self.assertAlmostEqual(r["Cmq_plus_Cmalphadot"] / e["cmq_plus_cmalphadot"], 1, delta=0.10, msg=r["mach"])
            self.assertAlmostEqual(r["CNq_plus_CNalphadot"] / e["cnq_plus_cnalphadot"], 1, delta=0.10, msg=r["mach"])
            self.assertAlmostEqual(r["CN_alpha"] / e["cn_alpha"], 1, delta=0.03, msg=r["mach"])

    def test_closed_imported_mesh_finds_its_base(self):
        # A closed Cart3D cone (base fan at x = 1, no component names): its rear-facing end becomes
        # the base, as on the parametric cone, and the two agree.
        n, tan = 16, math.tan(math.radians(10))
        with tempfile.TemporaryDirectory() as d:
            tri = Path(d) / "cone.tri"
            tri.write_text(cone_tri(10, 1.0, 8, n))
            flow = '[flow]\nmach = [2, 6]\nalpha_deg = 2\n'
            job = Path(d) / "job.toml"
            job.write_text(f'[body]\nkind = "mesh"\nfile = "{tri}"\n[reference]\narea = {math.pi * tan * tan}\n'
                           'length = 1\n' + flow)
            mesh = run("mesh", str(job), "--json")
            self.assertEqual(mesh.returncode, 0, mesh.stderr)
            self.assertEqual(json.loads(mesh.stdout)["components"]["base"], n)
            self.assertIn(f"{n} rear-facing triangles at the downstream end taken as the base", mesh.stderr)
            p = run("run", str(job), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            imported = json.loads(p.stdout)["derivatives"]
            # without [reference]: the base's area (the 16-gon's) and the x extent, as on parametric bodies
            bare = Path(d) / "bare.toml"
            bare.write_text(f'[body]\nkind = "mesh"\nfile = "{tri}"\n' + flow)
            p = run("run", str(bare), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            ref = json.loads(p.stdout)["reference"]
            self.assertAlmostEqual(ref["area"], n / 2 * tan * tan * math.sin(2 * math.pi / n), places=12)
            self.assertAlmostEqual(ref["length"], 1.0, places=12)
        q = run("run", self.write_job('[body]\nkind = "cone"\nhalf_angle_deg = 10\naxial_panels = 8\n'
                                      'circumferential_panels = 16\n' + flow), "--json")
        self.assertEqual(q.returncode, 0, q.stderr)
        for a, b in zip(imported, json.loads(q.stdout)["derivatives"]):
            self.assertAlmostEqual(a["CN_alpha"] / b["CN_alpha"], 1, delta=0.02, msg=a["mach"])
            self.assertAlmostEqual(a["xcp"], b["xcp"], delta=0.02, msg=a["mach"])

    def test_closed_sphere_runs_with_its_lee_in_the_newtonian_shadow(self):
        # A closed sphere (STL, no base): its lee faces downstream beyond the Mach angle, which no
        # linear solution holds. With the defaults it is Newtonian shadow, every case solves (steady
        # and harmonic), and the row says the lee is not modelled.
        sys.path.insert(0, str(SOURCE / "python"))
        from sphere_stl import write_sphere_stl
        with tempfile.TemporaryDirectory() as d:
            stl = Path(d) / "sphere.stl"
            write_sphere_stl(stl, 16, 24)
            job = Path(d) / "job.toml"
            job.write_text(f'[body]\nkind = "mesh"\nfile = "{stl}"\n[flow]\nmach = [1.5, 6, 20]\nk = [0, 0.1]\n'
                           f'[reference]\narea = {math.pi!r}\nlength = 2\nmoment_center = [1, 0, 0]\n'
                           '[motion]\nrigid = ["pitch", "plunge"]\n')
            p = run("run", str(job), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            out = json.loads(p.stdout)
            self.assertTrue(all(c["status"] == "ok" for c in out["cases"]), out["cases"])
            for row in out["derivatives"]:
                self.assertEqual(row["status"], "ok", row)
                self.assertIn("Newtonian shadow", row["message"])
                self.assertIn("shadow", row["method_reasons"]["blunt_faces"])
                self.assertTrue(math.isfinite(row["Cmq_plus_Cmalphadot"]))

    WING = ('[body]\nkind = "none"\n[[surface]]\nname = "wing"\nroot_chord = 1\nspan = {span}\ncount = {count}\n'
            '{extra}[flow]\nmach = {mach}\nalpha_deg = {alpha}\n{method}')

    def surface_json(self, **kw):
        args = {"span": 1, "count": 2, "extra": "", "mach": 2, "alpha": "[0, 2]", "method": ""}
        args.update(kw)
        p = run("run", self.write_job(self.WING.format(**args)), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        return json.loads(p.stdout)

    def test_isolated_wing_runs_with_its_components_and_reference(self):
        # Rectangular wing of aspect ratio 2 at M 2: linear theory's CN_alpha = (4/B)(1 - 1/(2BA))
        # (docs/lifting-surfaces.md); the reference defaults to the planform area and mean chord.
        j = self.surface_json()
        self.assertEqual(j["reference"], {"area": 2.0, "length": 1.0})
        d = j["derivatives"][0]
        B = math.sqrt(3)
        self.assertAlmostEqual(d["CN_alpha"] / (4 / B * (1 - 1 / (4 * B))), 1, delta=3e-3)
        self.assertEqual(d["method"]["lifting_surface_pressure"], "shock-expansion-ratio")
        c = j["cases"][1]
        self.assertEqual(sorted(c["components"]), ["wing_1", "wing_2"])
        for key in ["CN", "Cm", "Cl"]:
            self.assertAlmostEqual(sum(v[key] for v in c["components"].values()), c[key], places=12)
        self.assertAlmostEqual(c["Cl"], 0, places=12)  # symmetric: no rolling moment
        self.assertAlmostEqual(c["CD"], c["CN"] * math.sin(math.radians(2)), places=12)
        # Hinge at mid-chord, lift centre ahead of it: leading edge up on the first surface, whose
        # mirror image counts the same moment in its own (opposite) sense.
        w1, w2 = c["components"]["wing_1"], c["components"]["wing_2"]
        self.assertGreater(w1["Ch"], 0)
        self.assertAlmostEqual(w2["Ch"], -w1["Ch"], places=12)
        # Hinge at the leading edge: the lift behind it pushes the leading edge down.
        j = self.surface_json(extra="hinge_x = 0\n")
        self.assertLess(j["cases"][1]["components"]["wing_1"]["Ch"], 0)
        m = run("mesh", self.write_job(self.WING.format(span=1, count=2, extra="", mach=2, alpha=0, method="")), "--json")
        self.assertEqual(m.returncode, 0, m.stderr)
        self.assertEqual(json.loads(m.stdout)["surfaces"][0]["area"], 2.0)

    def test_a_subsonic_trailing_edge_carries_its_wake_by_the_reverse_flow_theorem(self):
        # A tapered wing with an unswept leading edge: its trailing edge (tan 0.75) is subsonic at
        # M 1.2 (B = 0.663), so its wake reaches back onto it. Reversed in the flow it is the same
        # taper with a straight trailing edge (the default sweep), no wake and a subsonic leading
        # edge; the reverse-flow theorem makes their lifts at a uniform incidence equal (measured
        # 1.3e-3 apart on 16 x 16). Both at M 1.2 and at M 1.5, where the edge is supersonic.
        def cn_alpha(sweep):
            j = self.surface_json(extra=f"tip_chord = 0.4\n{sweep}", span=0.8, mach="[1.2, 1.5]",
                                  method='[method]\nmodel = "linear"\n')
            return {d["mach"]: d["CN_alpha"] for d in j["derivatives"] if d["status"] == "ok"}
        forward, reverse = cn_alpha("sweep_deg = 0\n"), cn_alpha("")
        self.assertEqual(sorted(forward), [1.2, 1.5])
        for mach in (1.2, 1.5):
            self.assertAlmostEqual(forward[mach] / reverse[mach], 1, delta=0.003, msg=mach)

    FINNED = ('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 7\n'
              'axial_panels = 40\ncircumferential_panels = 16\nsymmetry = "half"\n{surface}'
              '[flow]\nmach = [1.5, 3]\nalpha_deg = [0, 2]\n'
              '[reference]\narea = {area}\nlength = 1\nmoment_center = [6, 0, 0]\n'
              '[method]\nmodel = "linear"\n[motion]\nrigid = ["pitch", "plunge"]{motion}\n')
    FIN = ('[[surface]]\nname = "fin"\nroot_chord = 1\ntip_chord = 0.4\nspan = 0.8\nx_root_le = 9\ncount = 4\n'
           'hinge_x = 9.5\n{extra}')

    def finned(self, surface, area='"base"', motion=""):
        text = self.FINNED.format(surface=surface, area=area, motion=motion)
        p = run("run", self.write_job(text), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        return json.loads(p.stdout)

    def test_fins_on_a_body_add_the_slender_body_interference(self):
        # Four fins on the cylinder of an ogive-cylinder, linear theory throughout: the body's rows
        # plus the exposed fins joined at their roots (the "wing alone", run isolated on the body's
        # reference) times K_W(B) on the fins and K_B(W) carried onto the body, NACA Report 1307's
        # slender-body factors at r/s = 0.5/1.3, here from its closed form.
        t = 0.5 / 1.3
        kw = (2 / math.pi) * ((1 + t ** 4) * (0.5 * math.atan(0.5 * (1 / t - t)) + math.pi / 4)
                              - t * t * ((1 / t - t) + 2 * math.atan(t))) / (1 - t) ** 2
        kb = (1 + t) ** 2 - kw
        both = self.finned(self.FIN.format(extra=""))
        body = self.finned("")
        # The wing alone: kind "none" (the fins meeting at the axis), the same flow and reference.
        rest = self.FINNED.format(surface="", area=repr(math.pi / 4), motion="").split("[flow]")[1]
        p = run("run", self.write_job('[body]\nkind = "none"\n' + self.FIN.format(extra="") + "[flow]" + rest),
                "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        wing = json.loads(p.stdout)
        for f, b, w in zip(both["derivatives"], body["derivatives"], wing["derivatives"]):
            self.assertEqual(f["status"], "ok", f["message"])
            for key in ("CN_alpha", "Cm_alpha", "CNq_plus_CNalphadot", "Cmq_plus_Cmalphadot"):
                self.assertAlmostEqual((f[key] - b[key]) / w[key], kw + kb, delta=1e-9, msg=key)
            self.assertEqual(f["method"]["fin_body_interference"], "slender-body")
            self.assertIn(f"K_W(B) = {kw:.4f}", f["method_reasons"]["fin_body_interference"])
        for f, w in zip(both["cases"], wing["cases"]):
            if f["alpha_deg"] == 0:
                continue
            c, d = f["components"], w["components"]
            for fin in ("fin_1", "fin_3"):
                self.assertAlmostEqual(c[fin]["CN"] / d[fin]["CN"], kw, delta=1e-9)
                self.assertAlmostEqual(c[fin]["Ch"] / d[fin]["Ch"], kw, delta=1e-9)
            self.assertAlmostEqual(c["fin_carryover_13"]["CN"] / (d["fin_1"]["CN"] + d["fin_3"]["CN"]), kb,
                                   delta=1e-9)
            self.assertAlmostEqual(c["fin_carryover_24"]["CN"], 0, places=12)
            self.assertNotIn("Ch", c["fin_carryover_13"])
            self.assertIn("nose", c)
            self.assertAlmostEqual(sum(v["CN"] for v in c.values()), f["CN"], places=10)
        # A sweep writes what the run prints.
        import h5py
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "f.h5"
            p = run("run", self.write_job(self.FINNED.format(surface=self.FIN.format(extra=""), area='"base"',
                                                             motion="")), "--out", str(out))
            self.assertEqual(p.returncode, 0, p.stderr)
            with h5py.File(out, "r") as h:
                for row, f in zip(h["derivatives"][:], both["derivatives"]):
                    self.assertAlmostEqual(row["CN_alpha"], f["CN_alpha"], places=10)

    def test_fins_on_a_body_deflected_alike_take_the_deflections_factors(self):
        # A pair of fins on the cylinder deflected alike by 2 deg (deflection_mode = "pitch"), linear
        # theory: at zero incidence each fin carries k_W(B) times the wing alone's deflected fin and
        # the body k_B(W) times the pair (NACA 1307's closed form in s/r, here); with incidence too,
        # the carryover's share of the fins' normal force is (K_B sin a cos d + k_B cos a sin d) /
        # (K_W sin a cos d + k_W cos a sin d), each part in proportion to the lift it makes.
        t = 0.5 / 1.3
        kw = (2 / math.pi) * ((1 + t ** 4) * (0.5 * math.atan(0.5 * (1 / t - t)) + math.pi / 4)
                              - t * t * ((1 / t - t) + 2 * math.atan(t))) / (1 - t) ** 2
        kb = (1 + t) ** 2 - kw
        lam = 1 / t
        a = math.asin((lam * lam - 1) / (lam * lam + 1))
        c = (lam * lam + 1) ** 2 / (lam * lam * (lam - 1) ** 2)
        e = (lam + 1) / (lam * (lam - 1))
        dw = (math.pi ** 2 / 4 * (lam + 1) ** 2 / lam ** 2 + math.pi * c * a - 2 * math.pi * e + c * a * a - 4 * e * a
              + 8 / (lam - 1) ** 2 * math.log((lam * lam + 1) / (2 * lam))) / math.pi ** 2
        db = kw - dw
        fin = self.FIN.format(extra='deflection_deg = 2\ndeflection_mode = "pitch"\n').replace("count = 4", "count = 2")
        both = self.finned(fin)
        rest = self.FINNED.format(surface="", area=repr(math.pi / 4), motion="").split("[flow]")[1]
        p = run("run", self.write_job('[body]\nkind = "none"\n' + fin + "[flow]" + rest), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        wing = json.loads(p.stdout)
        self.assertIn(f"k_W(B) = {dw:.4f}", both["derivatives"][0]["method_reasons"]["fin_body_interference"])
        sa, ca, sd, cd = math.sin(math.radians(2)), math.cos(math.radians(2)), math.sin(math.radians(2)), \
            math.cos(math.radians(2))
        for f, w in zip(both["cases"], wing["cases"]):
            self.assertEqual(f["status"], "ok", f["message"])
            c, d = f["components"], w["components"]
            fins = c["fin_1"]["CN"] + c["fin_2"]["CN"]
            self.assertAlmostEqual(c["fin_1"]["Ch"], c["fin_2"]["Ch"], places=12)  # alike
            if f["alpha_deg"] == 0:
                self.assertAlmostEqual(c["fin_1"]["CN"] / d["fin_1"]["CN"], dw, delta=1e-9)
                self.assertAlmostEqual(c["fin_carryover"]["CN"] / (d["fin_1"]["CN"] + d["fin_2"]["CN"]), db,
                                       delta=1e-9)
            else:
                self.assertAlmostEqual(c["fin_carryover"]["CN"] / fins,
                                       (kb * sa * cd + db * ca * sd) / (kw * sa * cd + dw * ca * sd), delta=1e-9)

    def test_fins_on_a_body_deflected_oppositely_take_the_roll_factor(self):
        # A pair of fins on the cylinder deflected oppositely by 2 deg (a roll control, the default
        # deflection_mode), linear theory: at zero incidence each fin carries the roll factor
        # (fins deflected oppositely on the body, slender-body theory; its value is checked in
        # tests/unit/slender_interference_test.cpp) times the wing alone's fin deflected alike (each
        # fin's root a wall), in its own sense; the body carries none of it, so the normal force is
        # the body alone's. With incidence too, the carryover is K_B(W)/K_W(B) of the pair's normal
        # force (the deflection's parts cancel across the pair).
        t = 0.5 / 1.3
        kw = (2 / math.pi) * ((1 + t ** 4) * (0.5 * math.atan(0.5 * (1 / t - t)) + math.pi / 4)
                              - t * t * ((1 / t - t) + 2 * math.atan(t))) / (1 - t) ** 2
        kb = (1 + t) ** 2 - kw
        fin = self.FIN.format(extra="deflection_deg = 2\n").replace("count = 4", "count = 2")
        both = self.finned(fin)
        body = self.finned("")
        rest = self.FINNED.format(surface="", area=repr(math.pi / 4), motion="").split("[flow]")[1]
        alike = fin + 'deflection_mode = "pitch"\n'
        p = run("run", self.write_job('[body]\nkind = "none"\n' + alike + "[flow]" + rest), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        wing = json.loads(p.stdout)
        reason = both["derivatives"][0]["method_reasons"]["fin_body_interference"]
        factor = float(re.search(r"deflected oppositely \(a roll control\) k_W\(B\) = ([0-9.]+)", reason).group(1))
        self.assertTrue(0.5 < factor < 0.95, reason)  # below k_W(B) alike (0.93), above the wing's 4/pi^2
        for f, w, b in zip(both["cases"], wing["cases"], body["cases"]):
            self.assertEqual(f["status"], "ok", f["message"])
            c, d = f["components"], w["components"]
            if f["alpha_deg"] == 0:
                for name, sense in [("fin_1", 1), ("fin_2", -1)]:
                    self.assertAlmostEqual(c[name]["CN"] / (sense * d[name]["CN"]), factor, delta=6e-5)
                    self.assertAlmostEqual(c[name]["Ch"] / d[name]["Ch"], factor, delta=6e-5)
                self.assertEqual(c["fin_carryover"]["CN"], 0)
                self.assertAlmostEqual(f["CN"], b["CN"], delta=1e-12)
                self.assertLess(f["Cl"], 0)  # the +y fin pushed up rolls it negatively
            else:
                fins = c["fin_1"]["CN"] + c["fin_2"]["CN"]
                self.assertAlmostEqual(c["fin_carryover"]["CN"] / fins, kb / kw, delta=1e-9)

    def test_fins_on_a_body_roll_on_walls_at_their_roots(self):
        # A rolling finned body (full symmetry, linear theory), a consistency check of the buildup:
        # the body alone has almost no roll damping (inviscid, axisymmetric); the fins' is the roll factor
        # (slender-body theory, checked in tests/unit/slender_interference_test.cpp) times the wing
        # alone's with each fin rolling on a wall at its root, so it damps, with no side force or
        # yaw, the same hinge moment on both fins in their own senses, and nothing carried onto the
        # body. Against strip theory without tips (2 fins, 4/beta, arms from the axis) it is
        # smaller: tip cones and the body's loss.
        fin = self.FIN.format(extra="").replace("count = 4", "count = 2")
        text = self.FINNED.format(surface=fin, area='"base"', motion="").replace('symmetry = "half"\n', "")
        text = text.replace('rigid = ["pitch", "plunge"]', 'rigid = ["pitch", "roll"]').replace(
            "alpha_deg = [0, 2]", "alpha_deg = [0, 2]\nk = 0.05")
        p = run("run", self.write_job(text), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        both = json.loads(p.stdout)
        p = run("run", self.write_job(text.replace(fin, "")), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        body = json.loads(p.stdout)
        reason = both["derivatives"][0]["method_reasons"]["fin_body_interference"]
        factor = float(re.search(r"rolling ([0-9.]+) of the wing alone's rolling on walls", reason).group(1))
        self.assertTrue(0.7 < factor < 0.85, reason)  # r/s = 0.385: between the wing's pi^2/16 and 1
        for d, b in zip(both["derivatives"], body["derivatives"]):
            self.assertLess(abs(b["Cl_p"]), 1e-3 * abs(d["Cl_p"]))  # the panelled body's facets: 2e-4 of it
            beta = math.sqrt(d["mach"] ** 2 - 1)
            # 2 (4/beta) integral of c(y) y^2 from 0.5 to 1.3 (chord 1 - 0.75 (y - 0.5)) on S = pi/4.
            strip = -2 * (4 / beta) * (1.375 * (1.3 ** 3 - 0.5 ** 3) / 3 - 0.75 * (1.3 ** 4 - 0.5 ** 4) / 4) / (
                math.pi / 4)
            self.assertLess(d["Cl_p"], 0.5 * strip * factor)
            self.assertGreater(d["Cl_p"], strip)
            self.assertAlmostEqual(d["CY_p"], 0, delta=1e-9)
            self.assertAlmostEqual(d["Cn_p"], 0, delta=1e-9)
        for c in both["cases"]:
            self.assertEqual(c["status"], "ok", c["message"])
            roll = c["motions"]["roll"]
            ch = [complex(roll["components"][f]["Ch"]["re"], roll["components"][f]["Ch"]["im"]) for f in ("fin_1", "fin_2")]
            self.assertAlmostEqual(abs(ch[0] - ch[1]), 0, delta=1e-12)
            self.assertGreater(abs(ch[0]), 1e-4)
            self.assertAlmostEqual(abs(complex(roll["CN"]["re"], roll["CN"]["im"])), 0, delta=1e-9)

    def test_fins_on_a_body_refuse_what_is_not_built_with_the_line(self):
        fin = self.FIN
        for surface, motion, words in [
                (fin.format(extra="count = 2\n").replace("count = 4\n", "", 1).replace("count = 2", "count = 1"), "",
                 "in pairs"),
                (fin.format(extra="deflection_deg = 2\n"), "", "deflected fins of a cruciform"),
                (fin.format(extra='deflection_mode = "pitch"\n'), "", "applies to a pair"),
                (fin.format(extra='deflection_mode = "up"\n').replace("count = 4", "count = 2"), "",
                 "'deflection_mode' must be"),
                (fin.format(extra=""), '\nrigid = ["pitch", "roll"]', "rolling cruciform"),
                (fin.format(extra="").replace("x_root_le = 9", "x_root_le = 2"), "", "tapering"),
                (fin.format(extra="").replace("x_root_le = 9", "x_root_le = 9.5"), "", "past the body"),
                (fin.format(extra="root_offset = 0.7\n"), "", "standing off the body")]:
            text = self.FINNED.format(surface=surface, area='"base"', motion="")
            if motion:
                text = text.replace('rigid = ["pitch", "plunge"]', motion.strip())
            p = run("run", self.write_job(text))
            self.assertEqual(p.returncode, 2, words + p.stderr)
            self.assertIn(words, p.stderr)
            self.assertRegex(p.stderr, r"\.toml:\d+:\d+: ", words)
        # On the body's surface given so is the default.
        a = self.finned(fin.format(extra="root_offset = 0.5\n"))
        b = self.finned(fin.format(extra=""))
        self.assertEqual(a["derivatives"], b["derivatives"])

    def test_a_pitch_deflection_turns_both_surfaces_alike(self):
        # deflection_mode = "pitch": both surfaces of a pair turn by delta in the plane's sense, so at
        # zero incidence the flat wing is the undeflected wing at alpha = delta with its normal force
        # tilted by delta (linear theory): CN cos(delta) of it and CA = CN sin(delta) (the tilted normal
        # pushes aft), no roll, and the same hinge moment on both surfaces.
        linear = '[method]\nmodel = "linear"\n'
        pitched = self.surface_json(extra='deflection_deg = 2\ndeflection_mode = "pitch"\n', alpha=0,
                                    method=linear)["cases"][0]
        plain = self.surface_json(alpha=2, method=linear)["cases"][0]
        d = math.radians(2)
        self.assertAlmostEqual(pitched["CN"] / (plain["CN"] * math.cos(d)), 1, delta=1e-12)
        self.assertAlmostEqual(pitched["CA"] / (plain["CN"] * math.sin(d)), 1, delta=1e-12)
        self.assertAlmostEqual(pitched["Cl"], 0, places=12)
        w1, w2 = pitched["components"]["wing_1"], pitched["components"]["wing_2"]
        self.assertAlmostEqual(w1["Ch"], w2["Ch"], places=12)
        self.assertAlmostEqual(w1["Ch"], plain["components"]["wing_1"]["Ch"], places=12)

    def test_a_deflection_is_an_incidence_about_the_surfaces_own_normal(self):
        one = lambda extra, alpha: self.surface_json(count=1, extra=extra, alpha=alpha,
                                                     method='[method]\nmodel = "linear"\n')["cases"][0]
        deflected = one("deflection_deg = 2\n", 0)
        pitched = one("", 2)
        # The deflected surface's normal force, along its tilted normal n cos d + x sin d, equals the
        # pitched one's (along the wind's normal there): in body axes it splits into CN and CA.
        self.assertAlmostEqual(math.hypot(deflected["CN"], deflected["CA"]), pitched["CN"], places=10)
        self.assertAlmostEqual(deflected["CA"], deflected["CN"] * math.tan(math.radians(2)), places=12)
        self.assertGreater(deflected["CN"], 0)
        # Two surfaces deflected alike in their own senses roll the wing and do not lift it.
        both = self.surface_json(count=2, extra="deflection_deg = 2\n", alpha=0)["cases"][0]
        self.assertAlmostEqual(both["CN"], 0, places=10)
        self.assertLess(both["Cl"], 0)  # the +y surface lifts: right wing up, left-wing-down roll
        # A single vertical fin (roll 90: span +z, normal x × z = -y) feels sideslip, not
        # incidence: wind from starboard (beta > 0) pushes it to port, as much as alpha lifts it.
        fin = self.surface_json(count=1, extra="roll_deg = 90\n", alpha="0\nbeta_deg = 2",
                                method='[method]\nmodel = "linear"\n')["cases"][0]
        self.assertAlmostEqual(fin["CN"], 0, places=12)
        self.assertAlmostEqual(fin["CY"], -pitched["CN"], places=10)

    def test_surface_components_and_their_motion_hinge_moments_are_in_the_hdf5_file(self):
        # /components and /motion_components hold what the JSON's components hold, also when the
        # file is merged from another slice's parts (read back from HDF5).
        import h5py
        name = self.write_job(self.WING.format(span=1, count=2, extra="", mach="[2, 3]", alpha="[0, 2]",
                                               method="k = 0.2\n"))
        p = run("run", name, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        cases = json.loads(p.stdout)["cases"]
        with tempfile.TemporaryDirectory() as d:
            one, two = Path(d) / "one.h5", Path(d) / "two.h5"
            self.assertEqual(run("run", name, "--out", str(one), "--quiet").returncode, 0)
            for i in ("0/2", "1/2"):
                self.assertEqual(run("run", name, "--out", str(two), "--shard", i, "--quiet").returncode, 0)
            for path in (one, two):
                with h5py.File(path) as f:
                    comps, motions = f["components"][...], f["motion_components"][...]
                self.assertEqual(len(comps), 2 * len(cases))
                self.assertEqual(len(motions), 2 * 2 * len(cases))  # pitch and plunge, two surfaces
                for r in comps:
                    c = cases[r["case"]]["components"][r["component"].decode()]
                    for key in ["CN", "CA", "CY", "Cm", "Cn", "Cl", "Ch"]:
                        self.assertAlmostEqual(r[key], c[key], places=12)
                for r in motions:
                    ch = cases[r["case"]]["motions"][r["motion"].decode()]["components"][r["component"].decode()]["Ch"]
                    self.assertAlmostEqual(r["Ch_re"], ch["re"], places=12)
                    self.assertAlmostEqual(r["Ch_im"], ch["im"], places=12)

    def test_a_vertical_fin_yawing_and_sliding_is_a_horizontal_one_pitching_and_plunging(self):
        # Roll 90 turns the surface onto the x-z plane (normal -y): yaw and side motion of the fin are
        # the horizontal surface's pitch and plunge seen from above, so (CY, Cn) of the one are (CN, Cm)
        # of the other, and so are the generalized forces, also with the hypersonic correction.
        def motions(extra, rigid):
            j = self.surface_json(count=1, span=2, extra=extra, mach=3, alpha=0,
                                  method=f'k = 0.2\n[motion]\nrigid = {rigid}\n[reference]\nmoment_center = [0.3, 0, 0]\n')
            return j["cases"][0], j["derivatives"][0]
        (fin, fin_row), (flat, flat_row) = motions("roll_deg = 90\n", '["yaw", "side"]'), motions("", '["pitch", "plunge"]')
        # Its yaw damping C_r - C_betadot (beta = -psi) is the pitch damping C_q + C_alphadot.
        self.assertAlmostEqual(fin_row["Cnr_minus_Cnbetadot"], flat_row["Cmq_plus_Cmalphadot"], places=10)
        self.assertAlmostEqual(fin_row["CYr_minus_CYbetadot"], flat_row["CNq_plus_CNalphadot"], places=10)
        self.assertNotIn("Cmq_plus_Cmalphadot", fin_row)
        # Static: wind from starboard pushes the fin to port, aft of the moment centre it turns the
        # nose into the wind (CY_beta = -CN_alpha, Cn_beta = -Cm_alpha > 0); a flat surface has none.
        self.assertAlmostEqual(fin_row["CY_beta"], -flat_row["CN_alpha"], places=10)
        self.assertAlmostEqual(fin_row["Cn_beta"], -flat_row["Cm_alpha"], places=10)
        self.assertGreater(fin_row["Cn_beta"], 0)
        for key in ("CY_beta", "Cn_beta", "Cl_beta"):
            self.assertAlmostEqual(flat_row[key], 0, places=12)
        for a, b in (("yaw", "pitch"), ("side", "plunge")):
            for part in ("re", "im"):
                self.assertAlmostEqual(fin["motions"][a]["CY"][part], flat["motions"][b]["CN"][part], places=10)
                self.assertAlmostEqual(fin["motions"][a]["Cn"][part], flat["motions"][b]["Cm"][part], places=10)
                self.assertAlmostEqual(fin["motions"][a]["CN"][part], 0, places=12)
        self.assertEqual(fin["gaf"]["modes"], ["yaw", "side"])
        for part in ("re", "im"):
            for i in range(2):
                for jj in range(2):
                    self.assertAlmostEqual(fin["gaf"][part][i][jj], flat["gaf"][part][i][jj], places=10)
        self.assertLess(flat["motions"]["pitch"]["Cm"]["im"], 0)  # damped, nose-right yaw too

    def test_a_rolling_wing_is_damped_as_strip_theory_less_its_tip_cones(self):
        # Rectangle c = 1, semi-span s = 4 (A = 8) rolling right-wing-down (h = -phi x X, incidence
        # ik phi y/c) at M 2, linear theory: outside the tip Mach cones strip theory is exact for an
        # incidence linear in y (its odd part integrates to zero over the forecone), DeltaCp = 4a/B;
        # each tip cone loses, at first order, half its two-dimensional lift (the tip's lift deficit
        # c^2/(4B) per unit incidence, the one CN_alpha = (4/B)(1 - 1/(2BA)) checks) at arm s. So
        # Im(Cl)/k = -(4/B)(2s^3/3 - s^2/(2B))/(S c^2), S = 2s c, to O(s/s^3): the deficit's offset
        # from the tip and the tip's share of the linear part, measured 0.3 % (s = 2..6 fit the
        # remainder as 0.03 s).
        j = self.surface_json(span=4, mach=2, alpha=0,
                              extra="chordwise_panels = 16\nspanwise_panels = 48\n",
                              method='k = 0.02\n[motion]\nrigid = ["roll", "pitch"]\n[method]\nmodel = "linear"\n')
        roll = j["cases"][0]["motions"]["roll"]
        B, s = math.sqrt(3), 4
        predicted = -(4 / B) * (2 * s ** 3 / 3 - s ** 2 / (2 * B)) / (2 * s)
        self.assertAlmostEqual(roll["Cl"]["im"] / 0.02 / predicted, 1, delta=6e-3)
        self.assertLess(roll["Cl"]["im"], 0)  # damped: right wing down lifts it
        for key in ("CN", "Cm", "CY"):  # antisymmetric: no lift, no pitch
            self.assertAlmostEqual(abs(complex(roll[key]["re"], roll[key]["im"])), 0, places=10)
        self.assertAlmostEqual(j["cases"][0]["gaf"]["im"][0][0], roll["Cl"]["im"], places=12)
        row = j["derivatives"][0]
        self.assertAlmostEqual(row["Cl_p"], roll["Cl"]["im"] / 0.02, places=10)
        self.assertAlmostEqual(row["Cn_p"], 0, places=10)

    def test_a_surface_mode_given_at_points_is_splined_onto_the_quads(self):
        # A lifting surface's mode is its structural points' displacements (x, y, z, dx, dy, dz),
        # carried onto the quads by the infinite plate spline of the normal displacement, which
        # reproduces a linear field exactly: rigid motions given as modes at scattered points must
        # give the rigid motions' loads, hinge moments and generalized forces (thick wing, unified
        # model, at incidence: the correction's linearization too), and a vertical fin's yaw as well.
        with tempfile.TemporaryDirectory() as d:
            def write_mode(name, field, points):
                with open(Path(d) / name, "w") as f:
                    f.write("# x, y, z, dx, dy, dz\nx,y,z,dx,dy,dz\n")
                    for x, y, z in points:
                        f.write(",".join(f"{v:.17g}" for v in (x, y, z, *field(x, y, z))) + "\n")
            pivot = 0.3
            scattered = [((0.37 * i) % 1.1 - 0.05, ((0.61 * i) % 2.2) - 1.1, 0.0) for i in range(1, 40)]
            write_mode("pitch.csv", lambda x, y, z: (z, 0, -(x - pivot)), scattered)
            write_mode("plunge.csv", lambda x, y, z: (0.2, -0.1, 1), scattered)  # in-plane parts do nothing
            write_mode("roll.csv", lambda x, y, z: (0, z, -y), scattered)
            wing = ('[body]\nkind = "none"\n[[surface]]\nname = "w"\nroot_chord = 1\nspan = 1\ncount = 2\n'
                    'airfoil = "double-wedge"\nthickness_ratio = 0.04\nchordwise_panels = 8\nspanwise_panels = 8\n'
                    '[flow]\nmach = [2, 6]\nalpha_deg = [0, 4]\nk = 0.2\n')
            motion = (f'[motion]\npivot = {pivot}\nrigid = ["pitch", "plunge", "roll"]\n'
                      'modes = [{name = "mp", file = "pitch.csv"}, {name = "mz", file = "plunge.csv"}, '
                      '{name = "mr", file = "roll.csv"}]\n')
            job = Path(d) / "w.toml"
            job.write_text(wing + motion)
            p = run("run", str(job), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            pairs = {"pitch": "mp", "plunge": "mz", "roll": "mr"}

            def check(cases):
                for c in cases:
                    self.assertEqual(c["status"], "ok", c["message"])
                    names = c["gaf"]["modes"]
                    for rigid, mode in pairs.items():
                        a, b = c["motions"][rigid], c["motions"][mode]
                        for key in ("CN", "Cm", "Cl", "CY", "Cn"):
                            for part in ("re", "im"):
                                self.assertAlmostEqual(b[key][part], a[key][part], delta=1e-9, msg=(rigid, key))
                        for comp, ch in a["components"].items():
                            self.assertAlmostEqual(b["components"][comp]["Ch"]["re"], ch["Ch"]["re"], delta=1e-9)
                        i, j = names.index(rigid), names.index(mode)
                        for part in ("re", "im"):
                            g = c["gaf"][part]
                            for n in range(len(names)):  # the mode's row and column are the rigid field's
                                self.assertAlmostEqual(g[j][n], g[i][n], delta=1e-9, msg=(rigid, n))
                                self.assertAlmostEqual(g[n][j], g[n][i], delta=1e-9, msg=(rigid, n))
            check(json.loads(p.stdout)["cases"])
            self.assertGreater(abs(json.loads(p.stdout)["cases"][1]["motions"]["mp"]["CN"]["re"]), 0.5)
            # A vertical fin (span +z, normal -y) yawing about the pivot, the mode given in its plane.
            fin_points = [(x, 0.0, z + 1.1) for x, _, z in [(p_[0], 0, p_[1]) for p_ in scattered]]
            write_mode("yaw.csv", lambda x, y, z: (y, -(x - pivot), 0), fin_points)
            fin = wing.replace("count = 2\n", "count = 1\nroll_deg = 90\n")
            job.write_text(fin + f'[motion]\npivot = {pivot}\nrigid = ["yaw"]\nmodes = [{{name = "my", file = "yaw.csv"}}]\n')
            p = run("run", str(job), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            pairs = {"yaw": "my"}
            check(json.loads(p.stdout)["cases"])
            # A structural model's form: the GRID cards of a Nastran bulk-data file (small and free
            # field; its other cards skipped) and a punch eigenvector table keyed by grid id, with a
            # grid of another part (999) that the table holds and the bdf does not.
            bulk = ["SOL 103", "CEND", "BEGIN BULK", "PSHELL  1       1       0.01", "MAT1    1       7.e10"]
            table = ["$TITLE   = WING MODES", "$EIGENVECTOR", "$EIGENVALUE =  1.0  MODE = 1"]
            for gid, (x, y, z) in enumerate(scattered, start=1):
                bulk.append(f"GRID,{gid},,{x:.10g},{y:.10g},{z:.10g}" if gid % 2 else
                            f"GRID    {gid:<8d}{'':8s}{x:<8.5f}{y:<8.5f}{z:<8.1f}")
                px, py, pz = (round(x, 5), round(y, 5), z) if gid % 2 == 0 else (x, y, z)
                table.append(f"{gid:10d}       G   {pz:18.10E}{0.0:18.10E}{-(px - pivot):18.10E}{2 * gid - 1:8d}")
                table.append(f"-CONT-                 {0.0:18.10E}{1.0:18.10E}{0.0:18.10E}{2 * gid:8d}")
            table.append(f"{999:10d}       G   {1.0:18.10E}{2.0:18.10E}{3.0:18.10E}{999:8d}")
            bulk.append("CQUAD4  1       1       1       2       3       4")
            bulk.append("ENDDATA")
            (Path(d) / "wing.bdf").write_text("\n".join(bulk) + "\n")
            (Path(d) / "modes.pch").write_text("\n".join(table) + "\n")
            job.write_text(wing + f'[motion]\npivot = {pivot}\nrigid = ["pitch"]\n'
                           'modes = [{name = "np", file = "modes.pch", grids = "wing.bdf"}]\n')
            p = run("run", str(job), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            pairs = {"pitch": "np"}
            check(json.loads(p.stdout)["cases"])
            # A grid of the bdf without a displacement, another coordinate system, large field, or
            # grids on a body: exit 2 with the file and line.
            for edit, words in [(lambda t: t.replace("ENDDATA", "GRID,500,,0.5,0.5,0\nENDDATA"),
                                 "wing.bdf:" + str(len(bulk)) + ": GRID 500 has no displacement in"),
                                (lambda t: t.replace("GRID,1,,", "GRID,1,2,"), "coordinate system CP='2'"),
                                (lambda t: t.replace("ENDDATA", "GRID,501,,0.5,0.5,0,3\nENDDATA"), "CD='3'"),
                                (lambda t: t.replace("ENDDATA", "GRID*   502\nENDDATA"), "GRID* cards")]:
                (Path(d) / "bad.bdf").write_text(edit("\n".join(bulk) + "\n"))
                job.write_text(wing + '[motion]\nrigid = ["pitch"]\n'
                               'modes = [{name = "np", file = "modes.pch", grids = "bad.bdf"}]\n')
                p = run("run", str(job))
                self.assertEqual(p.returncode, 2, words + p.stderr)
                self.assertIn("bad.bdf", p.stderr)
                self.assertIn(words.replace("wing.bdf", "bad.bdf"), p.stderr)
            job.write_text('[body]\nkind = "cone"\nhalf_angle_deg = 10\n[flow]\nmach = 2\nk = 0.1\n'
                           '[motion]\nmodes = [{name = "np", file = "modes.pch", grids = "wing.bdf"}]\n')
            p = run("run", str(job))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertRegex(p.stderr, r"w\.toml:\d+:\d+: .*'grids' gives a lifting surface's structural points")
            # Points that cannot carry a spline, or a file that is not one: exit 2, the file named.
            bad = {"four.csv": "0,0,0,1\n1,0,0,1\n0,1,0,1\n",
                   "nan.csv": "0,0,0,0,0,1\n1,0,0,0,0,nan\n0,1,0,0,0,1\n",
                   "line.csv": "0,-1,0,0,0,1\n0.5,0,0,0,0,1\n1,1,0,0,0,1\n",
                   "twice.csv": "0,-1,0,0,0,1\n1,1,0,0,0,1\n0,-1,0,0,0,2\n",
                   "half.csv": "0,0,0,0,0,1\n1,0,0,0,0,1\n0,1,0,0,0,1\n1,1,0,0,0,1\n"}
            words = {"four.csv": "four.csv:1: a lifting surface's mode gives x, y, z, dx, dy, dz",
                     "nan.csv": "nan.csv:2: a coordinate or displacement is not finite",
                     "line.csv": "lie on one line", "twice.csv": "twice.csv:3: this point and line 1's",
                     "half.csv": "both halves of a wing"}
            for name, text in bad.items():
                (Path(d) / name).write_text(text)
                job.write_text(wing + f'[motion]\nrigid = ["pitch"]\nmodes = [{{name = "m", file = "{name}"}}]\n')
                p = run("run", str(job))
                self.assertEqual(p.returncode, 2, name + p.stderr)
                self.assertIn(words[name], p.stderr)

    def test_a_cruciform_is_two_uncoupled_planar_wings(self):
        # Four flat rectangles (chord 1, span 1 from the axis: two planar wings of aspect ratio 2)
        # meeting at the axis. In linear theory a planar wing at incidence carries no sidewash on its
        # plane of symmetry, so the perpendicular fins feel nothing: the cruciform's CN_alpha is the
        # planar wing's (4/B)(1 - 1/(2BA)) on the two fins that lift, half of it on S_ref of all four
        # (the default), at every roll angle (the planes share it as cos^2 + sin^2); sideways the
        # same; its yaw is its pitch.
        base = '[body]\nkind = "none"\n[[surface]]\nname = "fin"\nroot_chord = 1\nspan = 1\ncount = 4\n'
        flow = ('[flow]\nmach = [2, 3]\nalpha_deg = [0, 2]\nbeta_deg = [0, 3]\nk = 0.1\n'
                '[motion]\npivot = 0.5\nrigid = ["pitch", "plunge", "yaw", "side"]\n[method]\nmodel = "linear"\n')
        rows = {}
        for roll in (0, 30, 45):
            p = run("run", self.write_job(base.replace("count = 4\n", f"count = 4\nroll_deg = {roll}\n") + flow),
                    "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            j = json.loads(p.stdout)
            rows[roll] = {d["mach"]: d for d in j["derivatives"]}
            for c in j["cases"]:
                self.assertEqual(c["status"], "ok", c["message"])
                self.assertEqual([f"fin_{i}" for i in range(1, 5)], list(c["components"]))
                if roll == 0 and c["alpha_deg"] == 2 and c["beta_deg"] == 0:
                    comps = c["components"]
                    for name in ("fin_2", "fin_4"):  # the vertical fins carry nothing
                        self.assertAlmostEqual(comps[name]["CN"], 0, places=12)
                        self.assertAlmostEqual(comps[name]["CY"], 0, places=12)
                    self.assertAlmostEqual(comps["fin_1"]["CN"], c["CN"] / 2, places=12)
                    self.assertAlmostEqual(comps["fin_3"]["CN"], c["CN"] / 2, places=12)
                    self.assertGreater(c["CN"], 0)
        for mach in (2, 3):
            B, A = math.sqrt(mach * mach - 1), 2
            exact = 0.5 * (4 / B) * (1 - 1 / (2 * B * A))
            d = rows[0][mach]
            self.assertAlmostEqual(d["CN_alpha"] / exact, 1, delta=5e-3)  # 16 x 16 panels: 0.13-0.23 %
            self.assertAlmostEqual(d["CY_beta"] / -d["CN_alpha"], 1, delta=1e-9)
            self.assertAlmostEqual(d["Cnr_minus_Cnbetadot"] / d["Cmq_plus_Cmalphadot"], 1, delta=1e-9)
            self.assertAlmostEqual(d["CYr_minus_CYbetadot"] / d["CNq_plus_CNalphadot"], 1, delta=1e-9)
            self.assertLess(d["Cmq_plus_Cmalphadot"], 0)
            for roll in (30, 45):
                for key in ("CN_alpha", "Cm_alpha", "CY_beta", "Cn_beta", "Cmq_plus_Cmalphadot"):
                    self.assertAlmostEqual(rows[roll][mach][key] / d[key], 1, delta=1e-9, msg=(roll, key))

    def test_tandem_surfaces_share_their_plane_and_wakes(self):
        # A narrow canard (chord 0.6, semi-span 0.5) ahead of a wide tail (chord 0.8, semi-span
        # 0.9, leading edge at 0.8), flat, M 1.6, linear theory, one layout with the canard's wake
        # (engine::MeshPlanforms; TandemSurfaces.* in the validation tests). The reverse-flow
        # theorem (Brown 1950; Ursell & Ward 1950) makes the total CN_alpha at a uniform incidence
        # the same with the flow reversed (the wide surface ahead), although each order loses a
        # different share to its wake; the canard, upstream of every disturbance of the tail, keeps
        # its isolated loads (to the layouts' difference).
        def job(surfaces, extra="", flow=""):
            text = '[body]\nkind = "none"\n'
            for name, chord, span, x in surfaces:
                text += (f'[[surface]]\nname = "{name}"\nroot_chord = {chord}\nspan = {span}\nx_root_le = {x}\n'
                         'count = 2\nchordwise_panels = 16\nspanwise_panels = 16\n')
            text += ('[flow]\nmach = 1.6\nalpha_deg = [0, 2]\n' + flow + '[method]\nmodel = "linear"\n'
                     '[reference]\narea = 2\nlength = 1\nmoment_center = [0.8, 0, 0]\n' + extra)
            p = run("run", self.write_job(text), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            return json.loads(p.stdout)
        canard, tail = ("canard", 0.6, 0.5, 0), ("tail", 0.8, 0.9, 0.8)
        forward = job([canard, tail])
        reverse = job([("tail", 0.8, 0.9, 0), ("canard", 0.6, 0.5, 1.0)])
        alone = {name: job([s]) for name, s in (("canard", canard), ("tail", tail))}
        cn = {key: j["derivatives"][0]["CN_alpha"] for key, j in
              (("forward", forward), ("reverse", reverse), ("canard", alone["canard"]), ("tail", alone["tail"]))}
        self.assertAlmostEqual(cn["forward"] / cn["reverse"], 1, delta=2e-3)  # measured 1.5e-4
        self.assertLess(cn["forward"] / (cn["canard"] + cn["tail"]), 0.95)  # the wake costs the tail 10 %
        case = forward["cases"][1]
        self.assertEqual(["canard_1", "canard_2", "tail_1", "tail_2"], list(case["components"]))
        isolated = alone["canard"]["cases"][1]["components"]
        self.assertAlmostEqual(case["components"]["canard_1"]["CN"] / isolated["canard_1"]["CN"], 1, delta=5e-3)
        parts = sum(c["CN"] for c in case["components"].values())
        self.assertAlmostEqual(parts / case["CN"], 1, delta=1e-12)
        # The moment about 0.8 and x_cp follow the parts: a canard's lift ahead of the centre.
        self.assertLess(forward["derivatives"][0]["Cm_alpha"], 0)
        # A deflected canard (count = 2: a roll control) rolls the tail through its wake, which the
        # isolated tail would not feel; pitch and plunge about the centre are damped.
        pitching = job([canard, tail], '[motion]\nrigid = ["pitch", "plunge"]\n', "k = 0.1\n")
        self.assertLess(pitching["derivatives"][0]["Cmq_plus_Cmalphadot"], 0)
        deflected = self.write_job(
            '[body]\nkind = "none"\n[[surface]]\nname = "canard"\nroot_chord = 0.6\nspan = 0.5\ncount = 2\n'
            'deflection_deg = 5\nchordwise_panels = 12\nspanwise_panels = 12\n[[surface]]\nname = "tail"\n'
            'root_chord = 0.8\nspan = 0.9\nx_root_le = 0.8\ncount = 2\nchordwise_panels = 12\nspanwise_panels = 12\n'
            '[flow]\nmach = 1.6\nalpha_deg = 0\n[method]\nmodel = "linear"\n')
        p = run("run", deflected, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        c = json.loads(p.stdout)["cases"][0]["components"]
        canard_roll = c["canard_1"]["Cl"] + c["canard_2"]["Cl"]
        tail_roll = c["tail_1"]["Cl"] + c["tail_2"]["Cl"]
        self.assertGreater(abs(canard_roll), 1e-3)
        self.assertGreater(abs(tail_roll), 0.05 * abs(canard_roll))
        self.assertAlmostEqual(c["tail_1"]["CN"], -c["tail_2"]["CN"], places=12)  # antisymmetric
        # Tandem cruciforms (count = 4 tables): two uncoupled planar tandem systems (docs, "Cruciform"),
        # so on one reference the pitch plane's CN_alpha is the planar pair's at every roll angle, and
        # in yaw the pair is its own pitch.
        planar = cn["forward"]
        for roll in (0, 45):
            text = ('[body]\nkind = "none"\n'
                    + "".join(f'[[surface]]\nname = "{n}"\nroot_chord = {ch}\nspan = {sp}\nx_root_le = {x}\n'
                              f'count = 4\nroll_deg = {roll}\nchordwise_panels = 16\nspanwise_panels = 16\n'
                              for n, ch, sp, x in (canard, tail))
                    + '[flow]\nmach = 1.6\nbeta_deg = [0, 2]\n[method]\nmodel = "linear"\n'
                      '[reference]\narea = 2\nlength = 1\nmoment_center = [0.8, 0, 0]\n')
            p = run("run", self.write_job(text), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            j = json.loads(p.stdout)
            d = j["derivatives"][0]
            self.assertAlmostEqual(d["CN_alpha"] / planar, 1, delta=1e-9, msg=roll)
            self.assertAlmostEqual(d["CY_beta"] / -planar, 1, delta=1e-9, msg=roll)
            self.assertEqual([f"{n}_{i}" for n in ("canard", "tail") for i in range(1, 5)],
                             list(j["cases"][0]["components"]))

    def test_a_tandem_mode_is_splined_on_each_surfaces_own_points(self):
        # A mode over tandem surfaces: each point belongs to the table nearest it in the plane and
        # each table is splined to its own points (engine::SplitModeByPlanform). Rigid pitch,
        # plunge and roll given so at scattered points on a canard and a tail are the rigid motions
        # (loads, hinge moments, generalized forces), with the unified model at incidence.
        with tempfile.TemporaryDirectory() as d:
            pivot = 0.9
            canard = [((0.29 * i) % 0.6, ((0.61 * i) % 1.0) - 0.5, 0.0) for i in range(1, 25)]
            tail = [(0.8 + (0.37 * i) % 0.8, ((0.53 * i) % 1.8) - 0.9, 0.0) for i in range(1, 40)]
            fields = {"pitch": lambda x, y, z: (z, 0, -(x - pivot)), "plunge": lambda x, y, z: (0, 0, 0.8),  # L_ref ẑ
                      "roll": lambda x, y, z: (0, z, -y)}
            for name, field in fields.items():
                with open(Path(d) / f"{name}.csv", "w") as f:
                    for x, y, z in canard + tail:
                        f.write(",".join(f"{v:.17g}" for v in (x, y, z, *field(x, y, z))) + "\n")
            with open(Path(d) / "canard-only.csv", "w") as f:
                for x, y, z in canard:
                    f.write(f"{x:.17g},{y:.17g},0,0,0,1\n")
            surfaces = ('[body]\nkind = "none"\n[[surface]]\nname = "canard"\nroot_chord = 0.6\nspan = 0.5\n'
                        'count = 2\nchordwise_panels = 8\nspanwise_panels = 8\n[[surface]]\n'
                        'name = "tail"\nroot_chord = 0.8\nspan = 0.9\nx_root_le = 0.8\ncount = 2\n'
                        'airfoil = "double-wedge"\nthickness_ratio = 0.04\nchordwise_panels = 8\n'
                        'spanwise_panels = 8\n[flow]\nmach = [1.6, 6]\nalpha_deg = [0, 4]\nk = 0.2\n')
            job = Path(d) / "t.toml"
            job.write_text(surfaces + f'[motion]\npivot = {pivot}\nrigid = ["pitch", "plunge", "roll"]\nmodes = ['
                           + ", ".join(f'{{name = "m_{n}", file = "{n}.csv"}}' for n in fields) + "]\n")
            p = run("run", str(job), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            cases = json.loads(p.stdout)["cases"]
            for c in cases:
                self.assertEqual(c["status"], "ok", c["message"])
                names = c["gaf"]["modes"]
                for rigid in fields:
                    a, b = c["motions"][rigid], c["motions"]["m_" + rigid]
                    for key in ("CN", "Cm", "Cl"):
                        for part in ("re", "im"):
                            self.assertAlmostEqual(b[key][part], a[key][part], delta=1e-9, msg=(rigid, key))
                    for comp, ch in a["components"].items():
                        self.assertAlmostEqual(b["components"][comp]["Ch"]["im"], ch["Ch"]["im"], delta=1e-9)
                    i, j = names.index(rigid), names.index("m_" + rigid)
                    for part in ("re", "im"):
                        for n in range(len(names)):
                            self.assertAlmostEqual(c["gaf"][part][j][n], c["gaf"][part][i][n], delta=1e-9)
            self.assertGreater(abs(cases[1]["motions"]["m_pitch"]["CN"]["re"]), 0.1)
            # Points on the canard alone leave the tail without its own: refused, naming it.
            job.write_text(surfaces + '[motion]\nrigid = []\nmodes = [{name = "m", file = "canard-only.csv"}]\n')
            p = run("run", str(job))
            self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
            self.assertIn("'tail'", p.stderr)
            self.assertIn("canard-only.csv", p.stderr)

    TWO_PLANES = ('[flow]\nmach = [2, 4]\nalpha_deg = [0, 3]\nbeta_deg = [0, 2]\nk = [0, 0.2]\n'
                  '[reference]\narea = 1\nlength = 1\nmoment_center = [5, 0, 0]\n[motion]\nrigid = ["pitch", "yaw"]\n')

    @staticmethod
    def table(name, x, count, roll, extra='airfoil = "double-wedge"\nthickness_ratio = 0.04\n'):
        return (f'[[surface]]\nname = "{name}"\nroot_chord = 1\ntip_chord = 0.4\nspan = 0.8\nx_root_le = {x}\n'
                f'count = {count}\nroll_deg = {roll}\nchordwise_panels = 8\nspanwise_panels = 8\n{extra}')

    def planes_json(self, tables, body='[body]\nkind = "none"\n'):
        p = run("run", self.write_job(body + "".join(tables) + self.TWO_PLANES), "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        return json.loads(p.stdout)

    def test_mesh_writes_the_surfaces_planform_outlines(self):
        # hypan mesh -o: the body's panels and each surface's planform (two triangles facing its
        # normal x^ x e), a component per surface named as its loads; on a half body those on the
        # stored side. The canard-control missile: canard_1, and tail_1, tail_2, tail_4 (tail_3 and
        # canard_2 are mirror images), each fin's root on the body's radius 0.5.
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "m.vtp"
            p = run("mesh", str(SOURCE / "jobs" / "canard-control-missile.toml"), "-o", str(out))
            self.assertEqual(p.returncode, 0, p.stderr)
            text = out.read_text()
            names = re.search(r"<!-- components: ([^>]*) -->", text).group(1).split()
            self.assertEqual(names[-4:], ["canard_1", "tail_1", "tail_2", "tail_4"])
            root = ET.fromstring(text.split("?>", 1)[1] if text.startswith("<?xml") else text)
            arrays = {a.get("Name"): a.text.split() for a in root.iter("DataArray") if a.get("Name")}
            points = [float(v) for v in next(a for a in root.iter("DataArray")
                                             if a.get("NumberOfComponents") == "3").text.split()]
            xyz = [points[i:i + 3] for i in range(0, len(points), 3)]
            comp = [int(v) for v in arrays["component"]]
            conn = [int(v) for v in arrays["connectivity"]]
            tail2 = [xyz[conn[3 * t + i]] for t, c in enumerate(comp) if names[c] == "tail_2" for i in range(3)]
            self.assertEqual(len(tail2), 6)
            self.assertAlmostEqual(min(q[2] for q in tail2), 0.5, places=12)  # +z fin from the radius
            self.assertAlmostEqual(max(q[2] for q in tail2), 1.3, places=12)
            self.assertAlmostEqual(min(q[0] for q in tail2), 9, places=12)
            normal = [float(v) for v in arrays["normal"]]
            for t, c in enumerate(comp):
                if names[c] == "tail_2":  # x^ x z^ = -y^
                    self.assertEqual([round(v, 12) for v in normal[3 * t:3 * t + 3]], [0, -1, 0])
            # Isolated surfaces: the outlines alone; STL as well.
            job = self.write_job('[body]\nkind = "none"\n' + self.table("c", 6, 2, 0) + self.table("t", 9, 4, 0))
            for name in ("s.vtp", "s.stl"):
                p = run("mesh", job, "-o", str(Path(d) / name))
                self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(Path(d, "s.stl").read_text().count("facet normal"), 12)

    def test_tables_in_two_perpendicular_planes(self):
        # A horizontal and a vertical pair at one station are the cruciform of the same fins (its
        # two planes solved apart, each one's thickness waves on the other's fins): every load,
        # derivative and damping the same, fin by fin (h_1, v_1, h_2, v_2 are fin_1 ... fin_4).
        cruciform = self.planes_json([self.table("fin", 9, 4, 0)])
        pairs = self.planes_json([self.table("h", 9, 2, 0), self.table("v", 9, 2, 90)])
        self.assertEqual(cruciform["derivatives"], pairs["derivatives"])
        names = {"fin_1": "h_1", "fin_2": "v_1", "fin_3": "h_2", "fin_4": "v_2"}
        for a, b in zip(cruciform["cases"], pairs["cases"]):
            for k in ("CN", "CA", "CY", "Cm", "Cn", "Cl"):
                self.assertEqual(a[k], b[k])
            for f, g in names.items():
                self.assertEqual(a["components"][f], b["components"][g])
        # A canard pair ahead of a cruciform tail: the canard and the tail's horizontal fins share
        # their plane (the canard's wake on the tail, the tandem layout), the tail's vertical fins
        # the other. In pitch the normal force and pitching moment are the canard and horizontal
        # tail pair's alone (the vertical fins feel no sidewash in linear theory, nor the unified
        # correction any); in yaw the side force is the vertical pair's alone; the axial force adds
        # the vertical fins' thickness drag and waves.
        mixed = self.planes_json([self.table("c", 6, 2, 0), self.table("t", 9, 4, 0)])
        plane = self.planes_json([self.table("c", 6, 2, 0), self.table("t", 9, 2, 0)])
        vertical = self.planes_json([self.table("t", 9, 2, 90)])
        for a, b, v in zip(mixed["cases"], plane["cases"], vertical["cases"]):
            self.assertEqual(a["status"], "ok", a["message"])
            self.assertAlmostEqual(a["CN"], b["CN"], delta=1e-12)
            self.assertAlmostEqual(a["Cm"], b["Cm"], delta=1e-12)
            self.assertAlmostEqual(a["CY"], v["CY"], delta=1e-12)
            self.assertAlmostEqual(a["components"]["t_2"]["CY"], v["components"]["t_1"]["CY"], delta=1e-12)
            self.assertAlmostEqual(a["components"]["t_1"]["CN"], b["components"]["t_1"]["CN"], delta=1e-12)
            self.assertGreater(a["CA"], b["CA"])
        for a, b, v in zip(mixed["derivatives"], plane["derivatives"], vertical["derivatives"]):
            self.assertAlmostEqual(a["CN_alpha"], b["CN_alpha"], delta=1e-12)
            self.assertAlmostEqual(a["CY_beta"], v["CY_beta"], delta=1e-12)
        # On a body: each table on its own radius with its own factors, both planes' carryovers.
        body = ('[body]\nkind = "ogive-cylinder"\nnose_length = 3\ndiameter = 1\ncylinder_length = 7\n'
                'axial_panels = 40\ncircumferential_panels = 16\n')
        finned = self.planes_json([self.table("c", 4, 2, 0), self.table("t", 9, 4, 0)], body)
        for c in finned["cases"]:
            self.assertEqual(c["status"], "ok", c["message"])
            self.assertEqual(sorted(k for k in c["components"] if "carryover" in k),
                             ["c_carryover", "t_carryover_13", "t_carryover_24"])
        # What couples the planes, or is not two perpendicular planes, is refused with the line.
        for tables, words in [
                ([self.table("c", 6, 2, 0), self.table("t", 9, 2, 45)], "45 deg apart"),
                ([self.table("c", 3, 2, 0), self.table("t", 9, 2, 90), self.table("u", 6, 2, 45)],
                 "more than two planes"),
                ([self.table("c", 6, 1, 0), self.table("t", 9, 2, 90)], "single surface"),
                ([self.table("c", 6, 1, 0), self.table("t", 9, 2, 0)], "same count"),
                ([self.table("c", 6, 2, 0), self.table("t", 9, 2, 180)], "turned 180 deg the other way"),
                ([self.table("c", 6, 2, 0, "deflection_deg = 2\n"), self.table("t", 9, 2, 90)],
                 "deflected oppositely"),
                ([self.table("c", 9, 2, 0), self.table("t", 9.5, 4, 0)], "overlaps")]:
            p = run("run", self.write_job('[body]\nkind = "none"\n' + "".join(tables) + self.TWO_PLANES))
            self.assertEqual(p.returncode, 2, words + p.stderr)
            self.assertIn(words, p.stderr)
            self.assertRegex(p.stderr, r"\.toml:\d+:\d+: ", words)
        # Deflected alike (a pitch control) the canard leaves the other plane alone: it runs.
        self.planes_json([self.table("c", 6, 2, 0, 'deflection_deg = 2\ndeflection_mode = "pitch"\n'),
                          self.table("t", 9, 2, 90)])

    def test_a_thick_cruciforms_fins_meet_each_others_waves(self):
        # Each wing's thickness waves cross the other's fins (the same Cp on both of their sides,
        # checked against the two-dimensional waves in LiftingSurface.ThicknessPressureOffThePlane*).
        # Double wedge, tau = 0.05, chord 1, M 2, linear theory.
        from scipy.integrate import quad
        fin = ('[body]\nkind = "none"\n[[surface]]\nname = "f"\nroot_chord = 1\nspan = SPAN\ncount = COUNT\n'
               'airfoil = "double-wedge"\nthickness_ratio = 0.05\n[flow]\nmach = 2\nalpha_deg = [0, 3]\n'
               '[method]\nmodel = "linear"\n[reference]\narea = 4\nlength = 1\n')

        def interference(span):  # per fin, CA on S_ref = 4 times 4 / 4 fins; and the cases
            cases = {}
            for count in (2, 4):
                p = run("run", self.write_job(fin.replace("COUNT", str(count)).replace("SPAN", str(span))), "--json")
                self.assertEqual(p.returncode, 0, p.stderr)
                cases[count] = json.loads(p.stdout)["cases"]
            for two, four in zip(cases[2], cases[4]):
                self.assertAlmostEqual(four["CN"], two["CN"], places=12)  # the waves load no fin
            return [four["CA"] - 2 * two["CA"] for two, four in zip(cases[2], cases[4])]
        # Fins longer than c/B: the whole crossing is two-dimensional, and its wave drag is the
        # integral over the gap d = B z of the autocorrelation of the section's slope,
        # (1/2)(int h' dx)^2 = 0 for a closed section (measured 2.3e-6 against CA 5.8e-3).
        for d in interference(1):
            self.assertLess(abs(d), 1e-5)
        # Fins of span 0.3 < c/B: the tips cut the crossing short and it adds drag. Reference: the
        # source sheet's potential at (x, 0, z), phi/U = -(1/pi) int h'(xi) (2/B) asin(min(1, s B/A)) dxi,
        # A^2 = (x - xi)^2 - B^2 z^2 (the span integral done exactly), and per fin, both sides,
        # 2 int_0^s -2 tau (2 phi(1/2, z) - phi(1, z)) dz (by parts over the double wedge's two
        # slopes). Measured within 8e-5 of it (+41 % on the two wings' own wave drag).
        B, tau, s = math.sqrt(3), 0.05, 0.3

        def phi(x, z):
            top = min(1.0, x - B * z)
            if top <= 0:
                return 0.0
            f = lambda xi: (tau if xi < 0.5 else -tau) * (2 / B) * math.asin(
                min(1.0, s * B / math.sqrt(max((x - xi) ** 2 - (B * z) ** 2, 1e-300))))
            return -quad(f, 0, top, points=[0.5] if top > 0.5 else None, limit=200)[0] / math.pi
        exact = quad(lambda z: 2 * (-2 * tau) * (2 * phi(0.5, z) - phi(1.0, z)), 0, s, limit=200)[0]
        for d in interference(s):
            self.assertAlmostEqual(d / exact, 1, delta=2e-3)  # 16 x 16 panels per fin

    def test_the_example_wing_modes_are_what_their_script_writes(self):
        with tempfile.TemporaryDirectory() as d:
            p = subprocess.run([sys.executable, str(SOURCE / "python" / "examples" / "cantilever_wing_modes.py"), d],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            for name in ("cantilever-bending.csv", "cantilever-torsion.csv"):
                self.assertEqual((Path(d) / name).read_text(), (SOURCE / "jobs" / "modes" / name).read_text(), name)

    def test_a_body_of_revolution_yaws_as_it_pitches_and_rolling_turns_its_normal_force(self):
        # Rolling a body of revolution leaves its surface in place: at alpha = 0 no load; at alpha its
        # normal force turns with it, d(CY)/d(phi) = -CN (in body axes the wind turns the other way).
        # Its yaw damping is its pitch damping (to the triangulation, measured 5e-4), and a rolling
        # body of revolution is undamped (the facets' share, measured 2e-5 of the pitch damping).
        name = self.write_job('[body]\nkind = "cone"\nhalf_angle_deg = 10\nlength = 1\n'
                              '[flow]\nmach = 3\nalpha_deg = [0, 4]\nk = 0.1\n'
                              '[motion]\nrigid = ["roll", "pitch", "plunge", "yaw"]\n')
        p = run("run", name, "--json")
        self.assertEqual(p.returncode, 0, p.stderr)
        out = json.loads(p.stdout)
        c0, c4 = out["cases"]
        row = out["derivatives"][0]
        self.assertAlmostEqual(row["Cnr_minus_Cnbetadot"] / row["Cmq_plus_Cmalphadot"], 1, delta=2e-3)
        self.assertAlmostEqual(row["CYr_minus_CYbetadot"] / row["CNq_plus_CNalphadot"], 1, delta=2e-3)
        self.assertLess(abs(row["Cl_p"]), 1e-3 * abs(row["Cmq_plus_Cmalphadot"]))
        # Static, the same symmetry: CY_beta = -CN_alpha, Cn_beta = -Cm_alpha (measured 2e-4), no Cl_beta.
        self.assertAlmostEqual(row["CY_beta"] / -row["CN_alpha"], 1, delta=1e-3)
        self.assertAlmostEqual(row["Cn_beta"] / -row["Cm_alpha"], 1, delta=1e-3)
        self.assertLess(abs(row["Cl_beta"]), 1e-9)
        with tempfile.TemporaryDirectory() as d:  # the columns of /derivatives
            import h5py
            self.assertEqual(run("run", name, "--out", f"{d}/r.h5", "--quiet").returncode, 0)
            with h5py.File(f"{d}/r.h5") as f:
                for key in ("Cl_p", "Cnr_minus_Cnbetadot", "CYr_minus_CYbetadot", "CY_beta", "Cn_beta"):
                    self.assertAlmostEqual(f["derivatives"][key][0], row[key], places=12)
        for key in ("CN", "CY", "Cm", "Cn"):
            self.assertLess(abs(complex(c0["motions"]["roll"][key]["re"], c0["motions"]["roll"][key]["im"])), 1e-9)
        self.assertAlmostEqual(c4["motions"]["roll"]["CY"]["re"] / -c4["CN"], 1, delta=1e-3)

    def test_a_thick_wings_derivatives_are_those_of_its_corrected_loads(self):
        # With model = "unified" a thick section's sides turn by its slopes at alpha = 0, where the
        # correction changes the lift slope: the derivatives row and the motions are the exact
        # linearization of the corrected steady loads (surface_cases.cpp, Linearize), so they equal
        # the cases' central difference (to its O(h^2)) and the in-phase pitch at small k (to O(k^2)).
        j = self.surface_json(span=2, mach=5, alpha="[-0.05, 0.05]",
                              extra='airfoil = "double-wedge"\nthickness_ratio = 0.08\n', method="k = 0.1\n")
        lo, hi = [c for c in j["cases"] if c["k"] == 0.1]
        h = math.radians(0.1)
        row = [d for d in j["derivatives"] if d["k"] == 0.1][0]
        for key, coefficient in (("CN_alpha", "CN"), ("Cm_alpha", "Cm")):
            self.assertAlmostEqual(row[key] / ((hi[coefficient] - lo[coefficient]) / h), 1, delta=1e-5)
        self.assertAlmostEqual(hi["motions"]["pitch"]["CN"]["re"] / row["CN_alpha"], 1, delta=1e-3)
        # The correction is there: the thick section's lift slope is 8 % above linear theory's (M 5).
        linear = self.surface_json(span=2, mach=5, alpha=0, extra='airfoil = "double-wedge"\nthickness_ratio = 0.08\n',
                                   method='[method]\nmodel = "linear"\n')["derivatives"][0]
        self.assertGreater(row["CN_alpha"] / linear["CN_alpha"], 1.05)

    def test_a_loaded_surface_in_sideslip_says_what_the_skew_leaves_out(self):
        # The Mach cones follow the body axis: the skew of a lifting planform against a wind with a
        # component along its span (the rolling moment of sweep in sideslip) is said, not computed.
        j = self.surface_json(alpha="[0, 4]\nbeta_deg = [0, 3]", extra="sweep_deg = 45\n")
        said = {(c["alpha_deg"], c["beta_deg"]): c["message"] for c in j["cases"]}
        self.assertIn("wind along the span (3.00 deg) skews the planform", said[(4, 3)])
        for key in ((0, 0), (0, 3), (4, 0)):  # unloaded, or no skew
            self.assertNotIn("skews", said[key])

    def test_a_flat_wing_in_a_flight_condition_has_the_plates_skin_friction(self):
        # Rectangle A = 2 (chord 1 = L_ref), alpha 0, laminar, adiabatic wall, Re 1e6 on the chord: each
        # side is the flat plate at the free-stream state, whose mean Cf over the chord is
        # 1.328 sqrt(C*/Re), C* = (T_e/T*) mu*/mu_e at the reference temperature
        # T* = T_e (0.45 + 0.55 T_w/T_e + 0.16 r (g-1)/2 M^2) (Meador & Smart 2005), r = Pr^(1/2),
        # Sutherland's law: CA_friction = 2 sides x Cf_mean (the planform is S_ref). A consistency
        # check of the integration over both sides (the formula is the engine's, coded again here; the
        # laws themselves are checked against published references in skin_friction_test.cpp).
        flight = "reynolds_number = 1e6\ntransition = \"laminar\"\n"
        j = self.surface_json(mach="[2, 6]", alpha="[0, 4]", method=flight)
        te, g, r = 216.65, 1.4, math.sqrt(0.72)
        mu = lambda t: t ** 1.5 / (t + 110.4)
        for c in j["cases"]:
            self.assertEqual(c["status"], "ok", c["message"])
            self.assertAlmostEqual(c["CA"], c["CA_pressure"] + c["CA_friction"], places=12)
            self.assertGreater(c["CA_friction"], 0)
            if c["alpha_deg"] != 0:
                continue
            m = c["mach"]
            tw = te * (1 + r * (g - 1) / 2 * m * m)
            ts = te * (0.45 + 0.55 * tw / te + 0.16 * r * (g - 1) / 2 * m * m)
            cf = 1.328 * math.sqrt(te / ts * mu(ts) / mu(te) / 1e6)
            self.assertAlmostEqual(c["CA_friction"] / (2 * cf), 1, delta=1e-9)
            self.assertAlmostEqual(c["CA_pressure"], 0, places=12)
        # A turbulent layer at Re 1e7 drags more than a laminar one there.
        lam = self.surface_json(mach=2, alpha=0, method="reynolds_number = 1e7\ntransition = \"laminar\"\n")
        turb = self.surface_json(mach=2, alpha=0, method="reynolds_number = 1e7\n")
        self.assertGreater(turb["cases"][0]["CA_friction"], 3 * lam["cases"][0]["CA_friction"])

    def test_a_thick_wing_has_wave_drag_and_no_lift_at_zero_incidence(self):
        # Double wedge, 5 % thick, aspect ratio 2 at M 2: linear theory's wave drag is the
        # two-dimensional 4 tau^2 / B (the tip cones' changes cancel in it for this section:
        # tests/validation/lifting_surface_test.cpp).
        thick = 'airfoil = "double-wedge"\nthickness_ratio = 0.05\n'
        linear = '[method]\nmodel = "linear"\n'
        c0, c2 = self.surface_json(extra=thick, method=linear)["cases"]
        B = math.sqrt(3)
        self.assertAlmostEqual(c0["CN"], 0, places=12)
        self.assertAlmostEqual(c0["CA"], c0["CA_pressure"], places=15)
        self.assertAlmostEqual(c0["CA"] / (4 * 0.05 ** 2 / B), 1, delta=3e-3)
        # Thickness leaves linear theory's lift unchanged.
        flat = self.surface_json(method=linear)["cases"][1]
        self.assertAlmostEqual(c2["CN"], flat["CN"], places=12)
        # At M 10 each face takes the exact wedge or expansion pressure at its own angle.
        hyp = self.surface_json(extra=thick, mach=10, alpha=0)["cases"][0]
        lin = self.surface_json(extra=thick, mach=10, alpha=0, method=linear)["cases"][0]
        self.assertGreater(hyp["CA"], 0)
        self.assertNotAlmostEqual(hyp["CA"] / lin["CA"], 1, places=2)

    def test_hypersonic_flat_wing_against_the_two_dimensional_shock_expansion_plate(self):
        # Aspect ratio 4 at M 10, alpha 5 deg. The exact 2-D plate (oblique shock below, Prandtl-Meyer
        # above): DeltaCp = 0.039518 (tests/unit/flat_plate_test.cpp). A consistency check: the
        # correction is built from that plate; the 3-D part is linear theory's tip loss 1/(2BA).
        j = self.surface_json(span=2, mach=10, alpha=5)
        B = math.sqrt(99)
        cn = j["cases"][0]["CN"]
        exact_2d = 0.039518096
        self.assertLess(abs(cn / exact_2d - 1), 0.05)
        self.assertAlmostEqual(cn / (exact_2d * (1 - 1 / (8 * B))), 1, delta=3e-3)
        linear = self.surface_json(span=2, mach=10, alpha=5, method='[method]\nmodel = "linear"\n')["cases"][0]["CN"]
        self.assertLess(linear / exact_2d, 0.9)  # linear theory alone is 11 % low here

    def test_a_pitching_wing_has_its_motion_loads_gafs_and_damping(self):
        # Rectangle A = 4, pitch and plunge about mid-chord (the moment centre).
        j = self.surface_json(span=2, mach="[2, 10]", alpha=0,
                              method='k = [0, 0.2]\n[reference]\nmoment_center = [0.5, 0, 0]\n')
        for c in j["cases"]:
            if c["k"] == 0:
                self.assertNotIn("motions", c)
                continue
            self.assertEqual(sorted(c["motions"]), ["pitch", "plunge"])
            # GAFs of the rigid fields: pitch does the moment's work about its pivot, plunge CN's.
            for jj, name in enumerate(c["gaf"]["modes"]):
                m = c["motions"][name]
                self.assertAlmostEqual(c["gaf"]["re"][0][jj], m["Cm"]["re"], places=12)
                self.assertAlmostEqual(c["gaf"]["im"][1][jj], m["CN"]["im"], places=12)
            # A plunge up is a downward relative flow: CN/zeta = -ik CN_alpha at low k.
            self.assertLess(c["motions"]["plunge"]["CN"]["im"], 0)
            # Each surface's hinge moment per unit motion: with the hinge line at the moment centre
            # the first surface's is its half of Cm; its mirror image counts it in its own sense.
            for m in c["motions"].values():
                ch = m["components"]
                for part in ["re", "im"]:
                    self.assertAlmostEqual(ch["wing_1"]["Ch"][part], m["Cm"][part] / 2, places=7)
                    self.assertAlmostEqual(ch["wing_2"]["Ch"][part], -m["Cm"][part] / 2, places=7)
        rows = {(d["mach"], d["k"]): d for d in j["derivatives"]}
        for d in rows.values():
            self.assertEqual(d["status"], "ok", d["message"])
            self.assertLess(d["Cmq_plus_Cmalphadot"], 0)  # damped
        # At M 10 first-order piston theory, DeltaCp = 4 a / M with a = theta (1 + ik (x - x_p)), gives
        # Cmq + Cmalphadot = -(4/M) int (x - 1/2)^2 dx = -1/(3M) per q c/V; linear theory departs from
        # it by O(1/M^2) and the tips (measured 0.6 %).
        self.assertAlmostEqual(rows[(10, 0.2)]["Cmq_plus_Cmalphadot"] / (-1 / 30), 1, delta=0.02)
        self.assertAlmostEqual(rows[(10, 0)]["Cmq_plus_Cmalphadot"], rows[(10, 0.2)]["Cmq_plus_Cmalphadot"],
                               delta=1e-3)

    def test_what_lifting_surfaces_do_not_do_yet_is_refused_with_the_line(self):
        base = '[body]\nkind = "none"\n[[surface]]\nroot_chord = 1\nspan = 1\n'
        flow = '[flow]\nmach = 2\n'
        for text, words in [
                ('[body]\nkind = "none"\n' + flow, "needs [[surface]]"),
                ('[body]\nkind = "cone"\nhalf_angle_deg = 10\n[[surface]]\nroot_chord = 1\nspan = 1\n' + flow,
                 "in pairs"),
                ('[body]\nkind = "cone"\nhalf_angle_deg = 10\n[[surface]]\nroot_chord = 1\nspan = 1\ncount = 2\n'
                 + flow, "tapering"),
                (base + 'count = 3\n' + flow, "count = 3"),
                (base + 'count = 4\nroot_offset = 0.5\n' + flow, "gap"),
                (base + 'count = 4\ndeflection_deg = 2\n' + flow, "deflected fins"),
                (base + 'count = 4\n' + flow + 'k = 0.1\n[motion]\nrigid = ["pitch", "roll"]\n', "rolling cruciform"),
                (base + 'count = 4\n' + flow + 'k = 0.1\n[motion]\nmodes = [{ name = "m1", file = "'
                 + (SOURCE / "README.md").as_posix() + '" }]\n', "modes of a cruciform"),
                (base + 'airfoil = "biconvex"\n' + flow, "needs thickness_ratio > 0"),
                (base + 'thickness_ratio = 0.05\n' + flow, "needs a section"),
                (base + flow + '[method]\ndisplacement = "effective-body"\n', "displacement"),
                (base + 'root_chord = 2\n' + flow, "root_chord"),
                (base + 'chordwise_panels = 500\n' + flow, "chordwise_panels"),
                (base + 'spam = 1\n' + flow, "did you mean 'span'"),
                (base + '[[surface]]\nroot_chord = 1\nspan = 1\n' + flow, "overlaps"),
                (base + '[[surface]]\nroot_chord = 1\nspan = 1\nx_root_le = 2\nroll_deg = 90\n' + flow,
                 "with tables in another plane"),
                (base + '[[surface]]\nroot_chord = 1\nspan = 1\nx_root_le = 2\ncount = 2\n' + flow, "same count")]:
            p = run("run", self.write_job(text))
            self.assertEqual(p.returncode, 2, text + p.stderr)
            self.assertIn(words, p.stderr, text)
            self.assertRegex(p.stderr, r"\.toml:\d+:\d+: ", text)

    def test_tangent_ogive_shorter_than_its_radius_is_refused(self):
        for kind, extra in [("ogive-cylinder", ""), ("bent-nose", "nose_deflection_deg = 2\n"),
                            ("blunted-ogive", "nose_radius = 0.05\n")]:
            name = self.write_job(f'[body]\nkind = "{kind}"\ndiameter = 1\nnose_length = 0.2\ncylinder_length = 2\n'
                                  f'{extra}[flow]\nmach = 2\n')
            for cmd in ("run", "mesh"):
                p = run(cmd, name, "--json")
                self.assertEqual(p.returncode, 2, f"{kind}: {p.stdout}")
                self.assertEqual(p.stdout, "")
                self.assertIn(f"{name}:4:", p.stderr)
                self.assertIn("nose_length >= diameter/2", p.stderr)

    def test_inspect_prints_the_moment_centre_used(self):
        name = self.write_job(self.SMALL_JOB + "[reference]\nmoment_center = [0.5, 0, 0]\n")
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "m.h5"
            self.assertEqual(run("run", name, "--out", str(out), "--quiet").returncode, 0)
            p = run("inspect", str(out))
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("moment centre [0.5, 0, 0]", p.stdout)

    def test_meta_threads_is_the_openmp_thread_count(self):
        import h5py
        name = self.write_job(self.SMALL_JOB)
        with tempfile.TemporaryDirectory() as d:
            out = Path(d) / "t.h5"
            p = subprocess.run([HYPAN, "run", name, "--out", str(out), "--quiet"], capture_output=True, text=True,
                               timeout=120, env=dict(os.environ, OMP_NUM_THREADS="3"))
            self.assertEqual(p.returncode, 0, p.stderr)
            with h5py.File(out) as f:
                self.assertEqual(f["meta"].attrs["threads"], 3)

    def test_non_finite_results_fail_and_print_no_numbers(self):
        import h5py
        import numpy as np
        loads = ["CN", "CA", "CY", "CL", "CD", "Cm", "Cn", "Cl", "xcp"]
        # A reference area of 1e-320 once overflowed every case; it is now refused at its line.
        p = run("run", self.write_job(self.SMALL_JOB + '[reference]\narea = 1e-320\n'))
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("'area' must lie in", p.stderr)
        with tempfile.TemporaryDirectory() as tmp:
            # A mode of 1e300 amplitude: generalized forces overflow; the case fails, no inf in the JSON.
            body = self.SMALL_JOB.split("[flow]")[0]
            job = Path(tmp) / "m.toml"
            job.write_text(body)
            vtp = Path(tmp) / "m.vtp"
            self.assertEqual(run("mesh", str(job), "-o", str(vtp)).returncode, 0)
            n = len(ET.parse(vtp).getroot().find(".//Points/DataArray").text.split()) // 3
            (Path(tmp) / "big.csv").write_text("vertex,dx,dy,dz\n" + "".join(f"{i},0,0,1e300\n" for i in range(n)))
            job.write_text(body + '[flow]\nmach = 2\nalpha_deg = 0\nk = 0.2\n[method]\nmodel = "linear"\n'
                           '[motion]\nrigid = ["pitch"]\nmodes = [{name = "big", file = "big.csv"}]\n')
            p = run("run", str(job), "--json")
            self.assertEqual(p.returncode, 4, p.stderr)
            c = json.loads(p.stdout)["cases"][0]
            self.assertEqual(c["status"], "failed")
            self.assertIn("non-finite", c["message"])
            self.assertEqual([c[k] for k in loads], [None] * len(loads))
            self.assertNotIn("Infinity", p.stdout)
            table = run("run", str(job)).stdout
            self.assertIn("failed", table)
            out = Path(tmp) / "n.h5"
            self.assertEqual(run("run", str(job), "--out", str(out), "--quiet").returncode, 4)
            with h5py.File(out) as f:
                self.assertTrue(all(s == b"failed" for s in f["cases"]["status"]))
                self.assertTrue(np.isnan(f["cases"]["CN"]).all())
            p = run("inspect", str(out), "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIsNone(json.loads(p.stdout)["cases"][0]["CN"])

    def test_two_mpi_ranks_and_two_shards_equal_one_process(self):
        import h5py
        import os
        import shutil
        name = self.write_job(self.SWEEP_JOB)
        env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                   OMPI_MCA_btl="self,vader", OMPI_MCA_btl_vader_single_copy_mechanism="none",
                   OMPI_MCA_oob_tcp_if_include="lo", OMPI_MCA_rmaps_base_oversubscribe="1",
                   # Under the sanitizer build: Open MPI's own allocations (from components it has
                   # unloaded, so no suppression can name them) are reported as leaks at exit.
                   ASAN_OPTIONS=os.environ.get("ASAN_OPTIONS", "") + ":detect_leaks=0")
        with tempfile.TemporaryDirectory() as d:
            ref, par, sh = Path(d) / "ref.h5", Path(d) / "mpi.h5", Path(d) / "shard.h5"
            self.assertEqual(run("run", name, "--out", str(ref), "--quiet").returncode, 0)
            mpirun = shutil.which("mpirun")
            self.assertIsNotNone(mpirun, "mpirun (openmpi-bin) is a dependency")
            p = subprocess.run([mpirun, "-n", "2", HYPAN, "run", name, "--out", str(par), "--quiet"],
                               capture_output=True, text=True, timeout=300, env=env)
            self.assertEqual(p.returncode, 0, p.stderr)
            # Job-array slices: the first leaves the file to the slice that completes the set.
            p0 = run("run", name, "--out", str(sh), "--shard", "0/2")
            self.assertEqual(p0.returncode, 0, p0.stderr)
            self.assertFalse(sh.exists())
            self.assertIn("still missing", p0.stderr)
            p1 = run("run", name, "--out", str(sh), "--shard", "1/2", "--quiet")
            self.assertEqual(p1.returncode, 0, p1.stderr)
            self.assertEqual(run("run", name, "--out", str(sh), "--shard", "2/2").returncode, 2)
            with h5py.File(ref) as a:
                for other in (par, sh):
                    with h5py.File(other) as b:
                        self.assertEqual(a["cases"][...].tolist(), b["cases"][...].tolist())
                        for g in a["cp"]:
                            self.assertTrue((a["cp"][g][...] == b["cp"][g][...]).all())
                with h5py.File(par) as b:
                    self.assertEqual(b["meta"].attrs["ranks"], 2)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
