"""The cantilever: the same document as `telenano cantilever --json`."""

import pytest

import telenano
from conftest import cli_json


def test_paper_example_matches_the_cli():
    py = telenano.cantilever(155e-6, 50e-6, 3e-6, 3e-6, kz=8, tilt_deg=15, poisson=0.27)
    cli = cli_json("cantilever", "--length", "155e-6", "--width", "50e-6", "--thickness", "3e-6",
                   "--tip-height", "3e-6", "--kz", "8", "--tilt-deg", "15", "--poisson", "0.27")
    assert py == cli
    assert py["kxz"] == pytest.approx(275.6, abs=0.1)
    assert py["ky"] == pytest.approx(2222.2, abs=0.1)


def test_with_material_matches_the_cli():
    py = telenano.cantilever(155e-6, 50e-6, 3e-6, 3e-6, youngs_modulus=169e9, yield_strength=7e9, density=2330)
    cli = cli_json("cantilever", "--length", "155e-6", "--width", "50e-6", "--thickness", "3e-6",
                   "--tip-height", "3e-6", "--youngs-modulus", "169e9", "--yield-strength", "7e9",
                   "--density", "2330")
    assert py == cli
    assert {"fz_max", "dtheta_max", "resonance_frequency"} <= py.keys()


def test_errors_name_the_argument():
    with pytest.raises(ValueError, match="tilt_deg"):
        telenano.cantilever(155e-6, 50e-6, 3e-6, 3e-6, kz=8, tilt_deg=95)
    with pytest.raises(ValueError, match="kz"):
        telenano.cantilever(155e-6, 50e-6, 3e-6, 3e-6)
    with pytest.raises(ValueError, match="temperature"):
        telenano.cantilever(155e-6, 50e-6, 3e-6, 3e-6, kz=8, temperature=-1)
