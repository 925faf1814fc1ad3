"""pytest tests of the Python module (run by ctest as python.pytest, with
PYTHONPATH at the build's python/ and GOUGE_SHEAR the gouge-shear program)."""
import json
import os
import subprocess

import numpy as np
import pytest

import gouge


def small_settings(**kw):
    s = gouge.ShearCellSettings()
    s.particles = 60
    s.strain = 0.02
    s.seed = 3
    for k, v in kw.items():
        setattr(s, k, v)
    return s


def sheared(settings, **cell_args):
    c = gouge.ShearCell(settings, **cell_args)
    c.compact()
    c.start_shear()
    c.shear_to(settings.strain)
    return c


def gouge_shear_hash(tmp_path, *args):
    exe = os.environ.get("GOUGE_SHEAR")
    if not exe:
        pytest.skip("GOUGE_SHEAR (the gouge-shear program) is not set")
    out = tmp_path / "run"
    subprocess.run([exe, "--particles", "60", "--strain", "0.02", "--seed", "3", "--quiet", "--out", str(out), *args],
                   check=True, capture_output=True)
    return json.loads((out / "summary.json").read_text())["state_hash"]


def test_same_trajectory_as_gouge_shear_walls_rolling(tmp_path):
    c = sheared(small_settings(), mu_r=0.1)
    assert c.state_hash() == gouge_shear_hash(tmp_path, "--mu-r", "0.1")


def test_same_trajectory_as_gouge_shear_lees_edwards_squares(tmp_path):
    c = sheared(small_settings(lees_edwards=True), shape="polygon", sides=4)
    assert c.shape == "polygon4"
    assert c.state_hash() == gouge_shear_hash(tmp_path, "--cell", "lees-edwards", "--shape", "polygon", "--sides", "4")


def test_overlap_per_step_defaults_by_shape():
    """None takes the shape's epsilon (5e-4 for polygons, 0 for disks); a value overrides it."""
    assert gouge.ShearCellSettings().overlap_per_step is None
    assert gouge.ShearCell(small_settings(), shape="polygon", sides=4).overlap_per_step == 5e-4
    assert gouge.ShearCell(small_settings()).overlap_per_step == 0.0
    assert gouge.ShearCell(small_settings(overlap_per_step=0.0), shape="polygon", sides=4).overlap_per_step == 0.0


def test_bad_arguments_raise_with_the_message():
    with pytest.raises(ValueError, match="shape must be 'disk' or 'polygon'"):
        gouge.ShearCell(small_settings(), shape="hexagon")
    with pytest.raises(gouge.Error, match="sides must be one of 3, 4, 5"):
        gouge.ShearCell(small_settings(), shape="polygon", sides=9)
    with pytest.raises(gouge.Error, match="no rolling friction"):
        gouge.ShearCell(small_settings(), shape="polygon", sides=6, mu_r=0.1)
    with pytest.raises(gouge.Error, match="need at least 2 particles"):
        gouge.ShearCell(small_settings(particles=1))
    with pytest.raises(gouge.Error, match="inertial number must lie in"):
        small_settings(inertial_number=2.0).validate()
    with pytest.raises(gouge.Error, match="relaxation must lie in"):
        small_settings(relaxation=2.0).validate()
    c = gouge.ShearCell(small_settings())
    with pytest.raises(gouge.Error, match="call start_shear"):
        c.measure()
    with pytest.raises(TypeError):
        c.step("many")


def test_arrays_have_the_right_shapes_units_and_are_views():
    s = small_settings()
    c = gouge.ShearCell(s, mu_r=0.1)
    c.compact()
    c.start_shear()
    x = c.positions
    before = x.copy()
    assert x.shape == (60, 2) and x.dtype == np.float64
    assert c.orientations.shape == (60,) and c.velocities.shape == (60, 3)
    assert not x.flags.writeable
    with pytest.raises(ValueError):
        x[0, 0] = 1.0
    report = c.step(20)
    assert report["strain"] == pytest.approx(c.strain) and report["iterations_per_step"] > 0
    assert not np.array_equal(x, before)  # a view: it follows the state without being fetched again
    d = c.diameters
    assert d.shape == (60,) and d.min() >= s.d_min - 1e-12 and d.max() <= s.d_max + 1e-12
    assert np.all((x[:, 0] >= 0.0) & (x[:, 0] < c.width))
    # the top wall moves at V = shear rate x H: the fastest particles move at most about that
    assert np.abs(c.velocities[:, 0]).max() < 2.0 * c.shear_rate * c.thickness


def test_stresses_are_in_the_units_of_the_settings():
    """The top wall carries the confining stress it is loaded with: sigma_yy of the wall ~ settings.pressure."""
    for pressure in (1.0, 2.5):
        c = sheared(small_settings(pressure=pressure))
        m = c.measure()
        assert m["wall_sigma_yy"] == pytest.approx(pressure, rel=0.05)
        assert m["stress"][1, 1] == pytest.approx(pressure, rel=0.3)
        assert m["p"] == pytest.approx(pressure, rel=0.3)


def test_contacts_give_the_measured_stress():
    """Love-Weber from the exported arrays, sigma = (1/V) sum f (x) l, equals measure()['stress']:
    forces in sigma_n d units on body i, branch vectors in d, in the same frame."""
    c = sheared(small_settings(), mu_r=0.1)
    k = c.contacts()
    n = len(k["i"])
    assert n > 0
    for key in ("point", "normal", "force", "branch"):
        assert k[key].shape == (n, 2)
    assert np.allclose(np.linalg.norm(k["normal"], axis=1), 1.0)
    fn = np.einsum("ij,ij->i", k["force"], k["normal"])
    assert np.all(fn >= -1e-9)  # unilateral: no tension
    sigma = np.einsum("ci,cj->ij", k["force"], k["branch"]) / (c.width * c.thickness)
    assert np.allclose(sigma, c.measure()["stress"], rtol=1e-12, atol=1e-12)
    m = c.measure()
    assert m["solid_fraction"] == pytest.approx(c.solid_fraction)
    assert 0.0 < m["q_over_p"] < 1.0
    a = c.anisotropy()
    assert a["harmonic_q_over_p"] == pytest.approx(0.5 * (a["a_c"] + a["a_n"] + a["a_t"]))
    assert np.all(c.normal_forces() > 0.0)


def test_checkpoint_resumes_the_same_trajectory(tmp_path):
    s = small_settings()
    a = gouge.ShearCell(s)
    a.compact()
    a.start_shear()
    a.shear_to(0.01)
    a.save_checkpoint(str(tmp_path / "cell.bin"))
    a.shear_to(0.02)
    b = gouge.ShearCell(s)
    b.compact()
    b.start_shear()
    b.load_checkpoint(str(tmp_path / "cell.bin"))
    assert b.strain == pytest.approx(0.01, abs=2e-4)
    b.shear_to(0.02)
    assert b.state_hash() == a.state_hash()
    v = b.velocities  # a view taken before a load stays valid (the state is restored in place)
    b.load_checkpoint(str(tmp_path / "cell.bin"))
    assert b.strain == pytest.approx(0.01, abs=2e-4) and np.isfinite(v).all() and v.shape == (60, 3)
    other = gouge.ShearCell(s, mu_r=0.1)
    other.compact()
    other.start_shear()
    with pytest.raises(gouge.Error, match="a checkpoint of a cell of disk Coulomb"):
        other.load_checkpoint(str(tmp_path / "cell.bin"))
    (tmp_path / "bad.bin").write_bytes(b"not a checkpoint at all, really not")
    with pytest.raises(gouge.Error, match="wrong magic number"):
        b.load_checkpoint(str(tmp_path / "bad.bin"))


def test_observer_is_called_and_can_stop():
    c = gouge.ShearCell(small_settings())
    c.compact()
    c.start_shear()
    seen = []

    def observer(cell):
        seen.append(cell.measure()["q_over_p"])
        return len(seen) < 3

    steps = c.shear_to(1.0, observer, every=5)
    assert steps == 15 and len(seen) == 3
    calls = []
    steps = c.shear_to(c.strain + 0.001, lambda cell: calls.append(cell.strain))  # returns None: goes on
    assert steps > 1 and len(calls) == steps


def test_block_average():
    rng = np.random.default_rng(1)
    b = gouge.block_average(list(rng.normal(size=4096)))
    assert abs(b["mean"]) < 4 * b["sem"] and b["sem"] == pytest.approx(1 / 64, rel=0.2)


def test_force_pdf_is_normalised_and_fitted():
    c = sheared(small_settings(particles=200, strain=0.05), mu_r=0.1)
    pdf = gouge.ForcePdf()
    count = 0
    for _ in range(8):  # several snapshots, as the study's PDFs pool them: one leaves the tail's fit to chance
        forces = list(c.normal_forces())
        pdf.add_forces(forces)
        count += len(forces)
        c.step(10)
    assert len(pdf) == count
    edges = np.linspace(0.0, 20.0, 401)
    density = pdf.density(list(edges))
    assert np.sum(density * np.diff(edges)) == pytest.approx(1.0, abs=1e-9)  # every f/<f> below 20
    fit = pdf.fit()
    assert fit["beta"] > 0.0
    with pytest.raises(gouge.Error, match="positive normal forces"):
        pdf.add_forces([])


def test_conjugate_gradient_switched_on_after_start_shear():
    s = small_settings(lees_edwards=True)
    c = gouge.ShearCell(s)
    with pytest.raises(gouge.Error, match="set_conjugate_gradient needs start_shear first"):
        c.set_conjugate_gradient(True)
    c.compact()
    c.start_shear()
    plain = gouge.ShearCell(s)
    plain.compact()
    plain.start_shear()
    assert plain.state_hash() == c.state_hash()  # the same packing: the compaction is not touched
    c.set_conjugate_gradient(True)
    fast, slow = c.step(5), plain.step(5)
    assert c.state_hash() != plain.state_hash()  # another solver, another trajectory
    assert fast["converged"] and slow["converged"]
    assert abs(c.measure()["solid_fraction"] - plain.measure()["solid_fraction"]) < 0.01


def test_ctrl_c_stops_a_long_compaction():
    """SIGINT during compact() raises KeyboardInterrupt at the next compaction step, not after
    the preparation (minutes at 4000 particles)."""
    import signal
    import sys
    import time
    code = ("import gouge, signal, sys\n"
            "signal.signal(signal.SIGINT, signal.default_int_handler)\n"  # even if the runner ignores SIGINT
            "s = gouge.ShearCellSettings(); s.particles = 4000\n"
            "c = gouge.ShearCell(s)\n"
            "print('compacting', flush=True)\n"
            "try:\n"
            "    c.compact()\n"
            "except KeyboardInterrupt:\n"
            "    print('interrupted', flush=True); sys.exit(7)\n"
            "print('finished', flush=True)\n")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, env=os.environ.copy())
    try:
        assert p.stdout.readline().strip() == "compacting"
    except AssertionError:
        p.kill()
        raise
    time.sleep(0.5)
    p.send_signal(signal.SIGINT)
    try:
        out, _ = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        pytest.fail("compact() went on for 30 s after SIGINT")
    assert p.returncode == 7 and "interrupted" in out, (p.returncode, out)
