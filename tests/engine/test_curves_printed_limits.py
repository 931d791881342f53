"""catalogs/curves.yaml where its datasheets print no curve: the peak limit is the printed maximum
torque up to the printed maximum speed (no entry has a peak curve, so E3's peak part checks
nothing), and the SP+ gearboxes carry the figures of the transcription their `source` names."""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_datasheet_curves import CURVES, EXTRACTED, N_RATED, RPM, constant

from app.engine.details import pair_details
from app.engine.study import size_study
from app.model.catalog import Catalog, load_catalog

#: 1FT7044-AK7, Table 4-8 as printed: M_max Inv (the recommended module's 18 A), n_max mech.
PRINTED_1FT7 = {"1FT7044-AK7": (15.0, 9000 * RPM, N_RATED * RPM)}   # N*m, rad/s, rad/s
#: (M_max, n_max, n_N) of every motor, as the extractions hold them in SI.
PEAK_LIMITS = {i: (f[3], f[4], f[2]) for i, f in EXTRACTED.items()} | PRINTED_1FT7

#: Siemens SP+ SP100 two-stage gearboxes (Equipment Manual 04/2025, chapter 6.5), as the
#: transcription catalog/siemens/gearbox_sp.csv holds them: ratio: (T2N N*m, T2max N*m, J_1
#: kg*m**2) per motor-frame column; the efficiency at full load is 0.94 in every row.
SP100 = {
    "03": {16: (232, 232, 6.4e-5), 20: (232, 232, 5.4e-5), 25: (290, 278, 5.2e-5),
           28: (232, 232, 4.3e-5), 35: (290, 278, 4.3e-5), 40: (232, 232, 3.8e-5),
           50: (290, 278, 3.8e-5), 70: (181, 181, 3.7e-5), 100: (193, 193, 3.7e-5)},
    "04-05": {16: (347, 278, 8.1e-5), 20: (347, 278, 7.0e-5), 25: (347, 278, 6.8e-5),
              28: (347, 278, 6.0e-5), 35: (347, 278, 5.9e-5), 40: (347, 278, 5.5e-5),
              50: (347, 278, 5.4e-5), 70: (347, 278, 5.4e-5), 100: (259, 207, 5.4e-5)},
}
SP100_FITS = {"03": ("1FT2-03",), "04-05": ("1FT2-04", "1FT2-05")}


@pytest.fixture(scope="module")
def catalog() -> Catalog:
    return load_catalog(CURVES)


@pytest.mark.parametrize("pds_id", PEAK_LIMITS)
def test_peak_limit_is_the_printed_maximum_torque_up_to_the_printed_maximum_speed(catalog,
                                                                                   pds_id):
    """A steady 0.8 M_max through the direct coupling (τ_m = τ_l) at the printed rated speed,
    just below and just above the printed maximum speed: M_τ,peak is 1.25 at each, M_v is
    n_max/n, and E3 adds only its S1 part (there is no peak curve to read)."""
    m_max, n_max, n_rated = PEAK_LIMITS[pds_id]
    motor, direct = catalog.pds_by_id(pds_id), catalog.transmission_by_id("direct")
    single = Catalog(pds_id, (motor,), (direct,))
    for speed in (n_rated, 0.999 * n_max, 1.001 * n_max):
        cycle = constant(speed, 0.8 * m_max)
        table = size_study(cycle, single).axis("x").real
        assert table.m_tau_peak[0, 0] == pytest.approx(1.25, rel=1e-12)
        assert table.m_v[0, 0] == pytest.approx(n_max / speed, rel=1e-12)
        assert (table.m_v[0, 0] >= 1) == (speed <= n_max)
        details = pair_details(cycle.axis("x"), cycle.t, cycle.weights, cycle.period, motor,
                               direct, 0.0)
        assert math.isnan(details.m_peak_curve)
        np.testing.assert_equal(details.m_envelope, details.m_s1)   # NaN above the rated speed


@pytest.mark.parametrize("column, ratio", [(c, r) for c in SP100 for r in SP100[c]])
def test_sp100_figures_are_the_transcribed_ones(catalog, column, ratio):
    t2n, t2max, j_1 = SP100[column][ratio]
    gearbox = catalog.transmission_by_id(f"SP100-2-i{ratio}-{column}")
    assert (gearbox.ratio, gearbox.efficiency) == (ratio, 0.94)
    assert (gearbox.t2n, gearbox.t2max) == pytest.approx((t2n, t2max), rel=1e-12)
    assert gearbox.j_t == pytest.approx(j_1, rel=1e-12)
    assert gearbox.fits == SP100_FITS[column]
