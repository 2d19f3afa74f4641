"""telenano.run (a custom trajectory through the experiments' pipeline)
and the simulated AFM."""

import numpy as np
import pytest

import telenano

# Down 30 mm (30 nm at the tip at alpha_p = 1e-6) in 1 s, hold, back up.
TOUCH = np.array([[0.0, 0, 0, 0], [0.2, 0, 0, 0], [1.2, 0, -30e-3, 0], [1.5, 0, -30e-3, 0], [2.5, 0, 0, 0]])


def test_run_ticks_the_pipeline_deterministically(tmp_path):
    seen = []
    a = telenano.run(TOUCH, out=tmp_path, progress=seen.append)
    b = telenano.run(TOUCH)
    assert list(a) == (tmp_path / "trace.csv").read_text().splitlines()[0].split(",")
    assert len(a["t_s"]) == 2501  # 2.5 s at 1 kHz, both ends
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    assert a["contact"].max() == 1.0  # it touched ...
    assert a["contact"][-1] == 0.0  # ... and came off
    assert a["fz_N"].min() < -50e-9  # the pull-off
    assert seen[-1] == 1.0
    assert (tmp_path / "session.tnrec").exists()
    assert len(telenano.read_recording(tmp_path / "session.tnrec")["t"]) == 2501


def test_run_takes_a_csv_trajectory(tmp_path):
    path = tmp_path / "t.csv"
    np.savetxt(path, TOUCH, delimiter=",", header="t,x,y,z", comments="")
    a = telenano.run(str(path), rate_hz=500.0)
    assert len(a["t_s"]) == 1251


def test_run_errors():
    with pytest.raises(ValueError, match="trajectory"):
        telenano.run(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="trajectory"):
        telenano.run(np.array([[0.0, 0, 0, 0], [0.0, 0, 0, 0]]))  # times must increase
    with pytest.raises(ValueError, match="rate_hz"):
        telenano.run(TOUCH, rate_hz=50000.0)  # beyond the session's 20 kHz


def test_afm_approach_jumps_in():
    ch = telenano.read_scan("synthetic:tips,xres=64,yres=64")[0]
    afm = telenano.SimulatedAfm(ch)
    assert afm.kz > 0
    n = 4000
    z = np.linspace(0.0, -30e-9, n)  # the tip from 20 nm above the apex (z = 0) to 30 nm below it
    r = afm.follow(np.column_stack([np.zeros(n), np.zeros(n), z]), 1e-4)
    assert r["contact"].max() == 1.0
    assert r["f_T_S_z"].max() > 0.0
    assert afm.status["fault"] == "none"  # a 30 nm press stays below Fz_max
    assert afm.step(1e-4) is None
    reading = afm.reading()
    assert reading["in_contact"] and "f_T_S" in reading


def test_simulated_afm_commands_steps_and_resets():
    afm = telenano.SimulatedAfm()  # synthetic:tips, the paper's instrument, seed 1
    same = telenano.SimulatedAfm("synthetic:tips", None, 1)
    other = telenano.SimulatedAfm(seed=2)

    def press(a):
        out = []
        for i in range(400):
            a.command(0.0, 0.0, -30e-9 * i / 400)
            a.step(1e-4)
            out.append(a.reading()["deflection"])
        return out

    first = press(afm)
    assert first == press(same)  # deterministic
    assert first != press(other)  # another noise seed
    assert afm.reading()["in_contact"]
    afm.reset()
    assert press(afm) == first  # reset restarts the run and its seed
    with pytest.raises(ValueError, match="dt"):
        afm.step(-1.0)
    with pytest.raises(ValueError):
        afm.command(float("nan"), 0.0, 0.0)
    with pytest.raises(OSError):
        telenano.SimulatedAfm("/nonexistent/scan.gsf")
    with pytest.raises(ValueError, match="^clearance"):
        telenano.SimulatedAfm(clearance=float("nan"))
    cfg = telenano.SimulatedAfm(config={"cantilever": {"kz": 0.5}})
    assert cfg.kz == pytest.approx(0.5)


def test_run_takes_config_positionally_as_a_dict(tmp_path):
    toml = tmp_path / "c.toml"
    toml.write_text("[control]\nalpha_f = 4e6\n")
    a = telenano.run(TOUCH, toml)
    b = telenano.run(TOUCH, {"control": {"alpha_f": 4e6}})
    c = telenano.run(TOUCH)
    assert all(np.array_equal(a[k], b[k]) for k in a)
    assert not np.array_equal(a["hand_fz_N"], c["hand_fz_N"])


def test_follow_in_a_thread_beside_python_work_gives_the_same_table():
    # follow releases the GIL for its loop, so this thread keeps running Python
    # beside it; the table is the one a follow on this thread gives.
    import threading
    surface = telenano.read_scan("synthetic:tips,xres=64,yres=64")[0]
    n = 5000
    setpoints = np.column_stack([np.zeros(n), np.zeros(n), np.linspace(0.0, -30e-9, n)])
    result = {}

    def work():
        result["table"] = telenano.SimulatedAfm(surface).follow(setpoints, 1e-4)

    worker = threading.Thread(target=work)
    worker.start()
    busy = 0
    while worker.is_alive():
        busy += sum(range(100))
    worker.join()
    assert busy >= 0
    here = telenano.SimulatedAfm(surface).follow(setpoints, 1e-4)
    assert list(result["table"]) == list(here)
    for k in here:
        assert np.array_equal(result["table"][k], here[k]), k
