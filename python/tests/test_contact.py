"""Contact mechanics: the same documents as `telenano contact md --json`,
the force curve, and the fit of w and z0."""

import numpy as np
import pytest

import telenano
from conftest import cli_json

SI = dict(radius=30e-9, youngs_modulus=169e9, poisson=0.3, work_of_adhesion=0.48)


def test_contact_md_matches_the_cli():
    py = telenano.contact_md(**SI, z0=0.3e-9)
    cli = cli_json("contact", "md", "--radius", "30e-9", "--youngs-modulus", "169e9", "--poisson", "0.3",
                   "--work-of-adhesion", "0.48", "--z0", "0.3e-9")
    assert py == cli
    assert py["lambda"] == pytest.approx(0.358, abs=1e-3)
    assert py["pull_off_force"] == pytest.approx(-80.7e-9, abs=0.1e-9)


def test_md_pull_off_matches_the_cli():
    assert telenano.contact.md_pull_off(0.5) == cli_json("contact", "md", "--lambda", "0.5", "--pull-off")


def test_md_load_and_delta_match_the_cli():
    from telenano import contact
    assert contact.md(1, load=0) == cli_json("contact", "md", "--lambda", "1", "--load", "0")
    assert set(contact.md(1, load=0)) == {"A", "delta", "m"}
    r = contact.md(1, delta=-0.5, branch="retract")
    assert r == cli_json("contact", "md", "--lambda", "1", "--delta", "-0.5", "--branch", "retract")
    assert set(r) == {"P", "A", "state"}
    assert contact.md(1, delta=-0.5) == r  # retract is the default branch
    a = contact.md(1, delta=-0.5, branch="approach")
    assert a == cli_json("contact", "md", "--lambda", "1", "--delta", "-0.5", "--branch", "approach")
    p = contact.md_pull_off(1)
    assert {"P_c", "A_c", "delta_off", "P_off"} <= set(p)


def test_md_errors():
    from telenano import contact
    with pytest.raises(ValueError, match="lam"):
        contact.md(-1.0, load=0)
    with pytest.raises(ValueError, match="load"):
        contact.md(1.0)  # neither load nor delta
    with pytest.raises(ValueError, match="load"):
        contact.md(1.0, load=0, delta=-0.5)
    with pytest.raises(ValueError, match="branch"):
        contact.md(1.0, delta=-0.5, branch="sideways")
    with pytest.raises(ValueError, match="branch"):
        contact.md(1.0, load=0, branch="retract")
    with pytest.raises(ValueError, match="delta"):
        contact.md(1.0, delta=float("nan"))
    with pytest.raises(ValueError, match="lam"):
        contact.md_pull_off(0.0)


def test_contact_is_a_submodule():
    import importlib
    assert importlib.import_module("telenano.contact") is telenano.contact
    assert callable(telenano.contact.force_curve)


def test_force_curve_summary_matches_the_cli(tmp_path):
    curve = telenano.contact.force_curve(**SI, z0=0.3e-9, points=501)
    cli = cli_json("contact", "md", "--radius", "30e-9", "--youngs-modulus", "169e9", "--poisson", "0.3",
                   "--work-of-adhesion", "0.48", "--z0", "0.3e-9", "--sweep", "--out", str(tmp_path / "c.csv"),
                   "--points", "501")["curve"]
    cli.pop("file")
    assert curve["summary"] == cli
    assert curve["force_N"].shape == (1002,)
    assert np.all(curve["approach"][:501] == 1) and np.all(curve["approach"][501:] == 0)
    assert curve["force_N"].min() == pytest.approx(cli["pull_off_force"])


def test_fit_adhesion_recovers_w_and_z0():
    md = telenano.contact_md(**SI, z0=0.3e-9)
    fit = telenano.fit_adhesion(md["pull_off_force"], md["jump_in_separation"], radius=30e-9,
                                youngs_modulus=169e9, poisson=0.3)
    assert fit["z0"] == pytest.approx(0.3e-9, rel=1e-9)
    assert fit["work_of_adhesion"] == pytest.approx(0.48, rel=1e-6)
    assert fit["pull_off_force"] == pytest.approx(md["pull_off_force"], rel=1e-9)


def test_errors_name_the_argument():
    with pytest.raises(ValueError, match="radius"):
        telenano.contact_md(-1.0, 169e9, 0.3, 0.48, z0=0.3e-9)
    with pytest.raises(ValueError, match="youngs_modulus"):
        telenano.contact_md(30e-9, -5.0, 0.3, 0.48, z0=0.3e-9)
    with pytest.raises(ValueError, match="z0"):
        telenano.contact_md(**SI)  # neither z0 nor sigma0
    with pytest.raises(ValueError, match="pull_off_force"):
        telenano.fit_adhesion(1e-9, 0.3e-9, radius=30e-9, youngs_modulus=169e9, poisson=0.3)
