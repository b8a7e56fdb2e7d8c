"""Coupled motions in the time domain: roll alone against the engine, the linear limit against the frequency domain,
the memory against a direct convolution of Ogilvie's kernel, impacts as impulses, and bad input."""

import logging
import math
from dataclasses import replace

import numpy as np
import pytest

import shiproll as sr
from shiproll.coupled import CoupledModel, HarmonicForces, Memory, fit_kernel, retardation_kernel, simulate
from shiproll.coupled.memory import infinite_frequency_added_mass

RTOL, ATOL = 1e-12, 1e-14


def roll_only(model, inertia=1.0):
    """The 1-dof model as a coupled one: roll alone, no memory, the inertia ``inertia`` [kg m^2]."""
    disp = 1000.0
    gz = model.restoring if isinstance(model.restoring, sr.GZCurve) else None
    w2 = model.omega_n**2
    return CoupledModel(("roll",), mass=[[inertia]], added_mass=[[0.0]], stiffness=[[w2 * inertia]],
                        displacement=disp, damping=[[2 * model.zeta * model.omega_n * inertia]],
                        roll_quadratic_damping=model.quadratic_damping * inertia,
                        roll_cubic_damping=model.cubic_damping * inertia, friction_moment=model.coulomb * inertia,
                        g=w2 * inertia / disp, gz=gz)


def moment(cm, excitation_rows):
    """The 1-dof excitation's harmonic rows ``(a, w, phase)`` per unit inertia as a coupled roll moment."""
    out = None
    for a, w, ph in excitation_rows:
        f = cm.roll_moment(a * cm.effective_roll_inertia, w, ph)
        out = f if out is None else out + f
    return out


def _pair(model, exc, barrier, y0, t_end, **kw):
    ref = sr.simulate(model, exc, barrier=barrier, y0=y0, t_span=(0.0, t_end), rtol=RTOL, atol=ATOL,
                      scheme="dopri5", **kw)
    cm = roll_only(model)
    rows = [] if exc is None else np.asarray(exc.harmonics(model)).reshape(-1, 3)
    forces = moment(cm, rows) if len(rows) else None
    got = simulate(cm, forces, barrier=barrier, x0=[y0[0]], v0=[y0[1]], t_span=(0.0, t_end), rtol=RTOL, atol=ATOL,
                   **kw)
    return ref, got


# ------------------------------------------------------------------ roll alone equals the 1-dof engine
def test_roll_alone_impacts_with_friction_equal_the_engine():
    """A harmonic moment, a barrier, quadratic damping and dry friction: every impact as the engine's, to 1e-8 s."""
    model = sr.RollModel(4.2, zeta=0.14, quadratic_damping=0.05, coulomb=0.84)
    exc = sr.HarmonicMoment(5.5, 4.8)
    ref, got = _pair(model, exc, sr.Barrier(math.radians(-10), 0.73), (0.0, 0.0), 60.0, capsize_angle=False)
    assert got.status == ref.status == 0
    assert len(got.impacts) == len(ref.impacts) > 40
    np.testing.assert_allclose(got.impacts["time"], ref.impacts["time"], rtol=0, atol=1e-8)
    np.testing.assert_allclose(got.impacts["velocity_before"], ref.impacts["velocity_before"], rtol=1e-7, atol=1e-10)


def test_roll_alone_coulomb_decay_sticks_where_the_engine_does():
    model = sr.RollModel(2.0, coulomb=0.23)
    ref, got = _pair(model, None, None, (0.5, 0.0), 30.0, capsize_angle=False)
    assert len(got.sticks) == len(ref.sticks) == 1 and got.sticks["kind"][0] == "friction"
    assert got.sticks["start"][0] == pytest.approx(ref.sticks["start"][0], abs=1e-8)
    assert got.sticks["angle"][0] == pytest.approx(ref.sticks["angle"][0], abs=1e-10)


def test_roll_alone_chattering_accumulates_and_releases_as_the_engine():
    """Chattering under a push into the barrier, a rest on it, and the release when the moment turns."""
    model = sr.RollModel(1e-3)
    exc = sr.HarmonicMoment(-5.0, 0.5)
    bar = sr.Barrier(-0.1, 0.5)
    ref, got = _pair(model, exc, bar, (0.0, 0.0), 9.0, capsize_angle=False)
    rs = ref.sticks[ref.sticks["kind"] == "barrier"]
    gs = got.sticks[got.sticks["kind"] == "barrier"]
    assert len(gs) == len(rs) == 1
    assert gs["start"][0] == pytest.approx(rs["start"][0], abs=1e-8)
    assert gs["end"][0] == pytest.approx(rs["end"][0], abs=1e-8)
    n = min(len(ref.impacts), len(got.impacts))
    assert n > 10
    np.testing.assert_allclose(got.impacts["time"][:n], ref.impacts["time"][:n], atol=1e-8)


def test_roll_alone_capsizes_at_the_engines_time():
    gz = sr.GZCurve(np.radians(np.arange(0, 91, 5.0)), 0.5 * np.sin(2 * np.radians(np.arange(0, 91, 5.0))) * 0.5)
    model = sr.RollModel(math.sqrt(gz.gm * 4.0), restoring=sr.GZCurve(gz.angle, gz.gz, scale=4.0))
    exc = sr.HarmonicMoment(0.9, 0.6 * model.omega_n)
    ref = sr.simulate(model, exc, y0=(0.0, 0.0), t_span=(0.0, 200.0), rtol=RTOL, atol=ATOL, scheme="dopri5")
    cm = CoupledModel(("roll",), mass=[[1.0]], added_mass=[[0.0]], stiffness=[[model.omega_n**2]],
                      displacement=1.0, g=4.0, gz=sr.GZCurve(gz.angle, gz.gz))
    got = simulate(cm, cm.roll_moment(0.9, 0.6 * model.omega_n), t_span=(0.0, 200.0), rtol=RTOL, atol=ATOL)
    assert ref.capsized and got.capsized
    assert got.t_end == pytest.approx(ref.capsize_time, abs=1e-8)


# ------------------------------------------------------------------ the linear coupled system
def sway_roll(**kw):
    return CoupledModel(("sway", "roll"), mass=np.diag([1000.0, 800.0]), added_mass=[[400.0, -50.0], [-50.0, 100.0]],
                        stiffness=np.diag([300.0, 4000.0]), damping=np.diag([50.0, 150.0]), displacement=1000.0, **kw)


def test_linear_steady_state_equals_the_impedance_solution():
    m = sway_roll()
    w = 0.9 * m.natural_roll_frequency
    f = m.roll_moment(100.0, w, 0.3)
    t = np.linspace(880.0, 900.0, 801)   # the sway transient (zeta 0.04 at 0.46 rad/s) has died away
    res = simulate(m, f, t_span=(0.0, 900.0), t_eval=t, capsize_angle=False, rtol=1e-10, atol=1e-13)
    X = np.linalg.solve(-w**2 * m.inertia - 1j * w * m.damping + m.stiffness, f.amplitude[0])
    exact = np.real(X[:, None] * np.exp(-1j * w * t))
    assert np.abs(res.x - exact).max() < 1e-7 * np.abs(X).max()


def test_an_impact_is_an_impulse_on_roll_alone():
    """Across an impact the generalised momentum (M + A_inf) x' changes in roll only."""
    m = sway_roll()
    bar = sr.Barrier(-0.05, 0.6)
    res = simulate(m, m.roll_moment(300.0, 2.0), barrier=bar, t_span=(0.0, 20.0), capsize_angle=False)
    assert len(res.impacts) > 3
    t_imp = res.impacts["time"][1]
    before = np.nonzero(res.t == t_imp)[0]
    assert before.size == 2   # the state just before and after the impact are both output
    dv = res.v[:, before[1]] - res.v[:, before[0]]
    dp = m.inertia @ dv
    assert abs(dp[0]) < 1e-9 * abs(dp[1])
    assert dv[1] == pytest.approx(res.impacts["velocity_after"][1] - res.impacts["velocity_before"][1], rel=1e-12)


def test_while_roll_rests_on_the_barrier_sway_moves_on():
    m = sway_roll(friction_moment=0.0)
    res = simulate(m, m.roll_moment(-800.0, 0.4), barrier=sr.Barrier(-0.05, 0.3), t_span=(0.0, 12.0),
                   x0={"sway": 0.2}, capsize_angle=False)
    stick = res.sticks[res.sticks["kind"] == "barrier"]
    assert len(stick) >= 1
    inside = (res.t > stick["start"][0] + 1e-6) & (res.t < stick["end"][0] - 1e-6)
    assert inside.sum() > 5
    np.testing.assert_array_equal(res.phi[inside], -0.05)
    assert np.ptp(res.position("sway")[inside]) > 1e-3


# ------------------------------------------------------------------ memory
def test_retardation_kernel_and_the_infinite_added_mass_of_a_closed_form():
    """``K(t) = 2 exp(-a t)`` has ``B = 2a / (a^2 + w^2)``, ``A - A_inf = -2 / (a^2 + w^2)``."""
    a, a_inf = 0.5, 3.0
    w = np.linspace(0.0, 2000.0, 800001)
    B = 2 * a / (a**2 + w**2)
    t = np.array([0.5, 1.0, 3.0])
    np.testing.assert_allclose(retardation_kernel(w, B, t), 2 * np.exp(-a * t), atol=2e-3)
    w2 = np.linspace(0.01, 60.0, 6000)
    est = infinite_frequency_added_mass(w2, a_inf - 2 / (a**2 + w2**2), 2 * a / (a**2 + w2**2), t_max=40.0)
    assert est == pytest.approx(a_inf, abs=5e-3)


def test_the_fit_recovers_a_rational_kernel_and_says_its_error():
    w = np.linspace(0.05, 6.0, 120)
    poles = np.array([-0.3 + 1.5j, -0.3 - 1.5j, -0.8 + 2.4j, -0.8 - 2.4j])
    r1 = 1 + 0.5j
    r2 = -(r1 / poles[0]).real * poles[2]          # K(0) = 0: no damping of a steady motion
    res = np.array([r1, np.conj(r1), r2, np.conj(r2)])
    K = np.sum(res / (1j * w[:, None] - poles), axis=1)
    fit = fit_kernel(w, K.real, K.imag / w, tol=1e-8)
    assert fit.order == 4 and fit.error < 1e-8
    np.testing.assert_allclose(np.sort_complex(fit.poles), np.sort_complex(poles), atol=1e-7)
    t = np.linspace(0, 10, 11)
    np.testing.assert_allclose(fit.kernel(t), np.real(np.sum(res * np.exp(poles * t[:, None]), axis=1)), atol=1e-8)
    low = fit_kernel(w, K.real, K.imag / w, tol=1e-8, max_order=2)
    assert low.order == 2 and low.error > 0.05   # the best order-2 fit, and it says how far off it is
    # a wrong A_inf: the fit that estimates it finds the offset
    off = fit_kernel(w, K.real, K.imag / w + 0.7, tol=1e-8, estimate_inf=True)
    assert off.correction == pytest.approx(0.7, rel=1e-6) and off.error < 1e-8


def _convolution_decay(model, kernels, x0, t, v0=None):
    """Free decay by a direct convolution of the kernels (trapezoidal rule; Newmark's average acceleration)."""
    n = len(model.dofs)
    Mt = model.inertia
    C = model.stiffness
    D = model.damping
    dt = t[1] - t[0]
    nt = t.size
    x = np.zeros((nt, n))
    v = np.zeros((nt, n))
    a = np.zeros((nt, n))
    x[0] = x0
    v[0] = 0.0 if v0 is None else v0
    a[0] = np.linalg.solve(Mt, -C @ x[0] - D @ v[0])
    K0 = kernels[0]
    lhs = Mt + dt / 2 * (D + 0.5 * dt * K0) + dt**2 / 4 * C
    for k in range(nt - 1):
        # the history part of the convolution at step k+1: trapezoid over 0..k (weight 1/2 at 0), K(t_{k+1} - t_m)
        kk = kernels[k + 1:0:-1]                        # K(t_{k+1} - t_m), m = 0..k
        w = np.full(k + 1, dt)
        w[0] = dt / 2
        hist = np.tensordot(kk, w[:, None] * v[:k + 1], axes=([0, 2], [0, 1]))
        # unknown a_{k+1}: v_{k+1} = v_k + dt/2 (a_k + a), x_{k+1} = x_k + dt v_k + dt^2/4 (a_k + a)
        vp = v[k] + dt / 2 * a[k]
        xp = x[k] + dt * v[k] + dt**2 / 4 * a[k]
        rhs = -(C @ xp) - D @ vp - hist - 0.5 * dt * K0 @ vp
        a[k + 1] = np.linalg.solve(lhs, rhs)
        v[k + 1] = vp + dt / 2 * a[k + 1]
        x[k + 1] = xp + dt**2 / 4 * a[k + 1]
    return x, v


@pytest.fixture(scope="module")
def box_model(tmp_path_factory):
    """A box barge free in sway, heave and roll, potential flow only (no viscous damping)."""
    from shiproll.hull import Hull, cummins_model

    logging.getLogger("capytaine").setLevel(logging.ERROR)
    box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(10, 6, 4))
    om = np.r_[np.linspace(0.05, 0.6, 12), np.linspace(0.7, 3.6, 30)]   # dense where slow sway lives
    cache = tmp_path_factory.mktemp("bem")
    m = cummins_model(box, kg=1.0, kxx=1.6, omegas=om, damping="none", lid=True, cache_dir=cache, progress=False,
                      tol=0.003, max_order=20)
    return box, om, cache, m


@pytest.mark.slow
def test_memory_free_decay_equals_a_direct_convolution_of_ogilvies_kernel(box_model):
    """Free decays of roll, heave and sway: the state-space memory against a direct convolution of Ogilvie's kernel
    ``K(t) = (2 / pi) int B cos(w t) dw`` of the BEM's damping (interpolated on a fine grid, zero above the highest
    frequency solved), within 0.5 % of the amplitude over 20 periods.

    Both models are one system: ``A_inf`` is Ogilvie's estimate from the frequencies solved, ``A(w)`` follows from it
    and the kernel, and the state-space memory is fitted to that ``A(w)`` and ``B(w)``, so the check is the fit and
    its time integration against the convolution."""
    box, om, cache, m = box_model
    from shiproll.hull.seakeeping import hydrodynamics

    hydro = hydrodynamics(box, om, kg=1.0, dofs=m.dofs, lid=True, cache_dir=cache, progress=False)
    A = hydro.added_mass.transpose("omega", "influenced_dof", "radiating_dof").values
    B = hydro.radiation_damping.transpose("omega", "influenced_dof", "radiating_dof").values
    # above the highest frequency solved the damping falls as (w_max / w)^4 up to 4 w_max, so that the kernel's
    # quadrature does not ring at a cut-off; the memory is fitted on those frequencies too
    w_max = om.max()
    tail = np.linspace(w_max, 4 * w_max, 31)[1:]
    om_ext = np.r_[om, tail]
    B_ext = np.concatenate([B, B[-1] * ((w_max / tail) ** 4)[:, None, None]])
    wf = np.linspace(0.0, om_ext.max(), 16001)
    Bf = np.stack([np.stack([np.interp(wf, np.r_[0.0, om_ext], np.r_[0.0, B_ext[:, i, j]]) for j in range(3)], -1)
                   for i in range(3)], axis=1)
    Af = np.stack([np.stack([np.interp(wf[1:], om, A[:, i, j]) for j in range(3)], -1) for i in range(3)], 1)
    upper = wf[1:] <= w_max                       # Ogilvie's A_inf from the frequencies solved
    a_inf = infinite_frequency_added_mass(wf[1:][upper], Af[upper], Bf[1:][upper], t_max=200.0, n_t=20000)
    tk = np.linspace(0.0, 200.0, 40001)
    K = retardation_kernel(wf, Bf, tk)
    a_w = a_inf - np.trapezoid(np.sin(np.multiply.outer(om_ext, tk))[:, :, None, None] * K[None], tk, axis=1) / \
        om_ext[:, None, None]
    memory = Memory.fit(om_ext, a_w, B_ext, a_inf, m.dofs, tol=0.003, max_order=20)
    keep = np.zeros((3, 3), bool)      # the couplings the memory retained (the others are below 1e-3)
    for di, dj in memory.fits:
        keep[m.dofs.index(di), m.dofs.index(dj)] = True
    # sway on a spring (a flume's), so that it too decays as an oscillation, at about 1.5 rad/s
    w_sway = 1.5
    spring = np.diag([w_sway**2 * (m.mass[0, 0] + np.interp(w_sway, om, A[:, 0, 0])), 0.0, 0.0])
    ss = replace(m, gz=None, added_mass=a_inf, memory=memory, stiffness=m.stiffness + spring)
    conv = replace(ss, memory=None)
    for name, x0, v0, w_n in (("roll", {"roll": 0.05}, None, ss.natural_roll_frequency),
                              ("heave", {"heave": 0.05}, None, 1.9), ("sway", {"sway": 0.05}, None, w_sway)):
        T = 2 * math.pi / w_n
        t = np.arange(0.0, 20 * T, T / 600)
        kernels = retardation_kernel(wf, Bf * keep, t)
        start = np.array([(x0 or {}).get(d, 0.0) for d in m.dofs])
        ref_x, ref_v = _convolution_decay(conv, kernels, start, t, np.array([(v0 or {}).get(d, 0.0) for d in m.dofs]))
        got = simulate(ss, x0=x0, v0=v0, t_span=(0.0, t[-1]), t_eval=t, rtol=1e-10, atol=1e-13, capsize_angle=False)
        i = m.dofs.index(name)
        assert np.abs(got.x[i] - ref_x[:, i]).max() < 5e-3 * np.abs(ref_x[:, i]).max(), name


def test_linear_limit_equals_the_frequency_domain_raos(box_model):
    """Sway, heave and roll in beam waves: steady amplitudes and phases as :func:`shiproll.hull.raos`'s within 1 %."""
    box, om, cache, m = box_model
    from shiproll.hull.seakeeping import hydrodynamics, hydrostatic_stiffness, mass_matrix, solve_motions

    hydro = hydrodynamics(box, om, kg=1.0, dofs=m.dofs, lid=True, cache_dir=cache, progress=False)
    damp = {"roll": 400.0}
    lin = replace(m, gz=None, damping=np.diag([0.0, 0.0, 400.0]))
    fd = solve_motions(hydro, mass_matrix(m.displacement, kxx=1.6, dofs=m.dofs),
                       hydrostatic_stiffness(box, kg=1.0, dofs=m.dofs), dampers=damp)
    for w in (om[8], om[14], om[20]):
        T = 2 * math.pi / w
        t = np.linspace(290 * T, 300 * T, 1001)
        res = simulate(lin, lin.regular_wave(1e-3, w), t_span=(0.0, t[-1]), t_eval=t, rtol=1e-9, atol=1e-13,
                       capsize_angle=False)
        G = np.column_stack([np.ones_like(t), t, np.cos(w * t), np.sin(w * t)])   # sway drifts: a trend
        co = np.linalg.lstsq(G, res.x.T, rcond=None)[0]
        X = (co[2] + 1j * co[3]) / 1e-3
        R = fd.rao.sel(omega=w, wave_heading=math.pi / 2).values
        np.testing.assert_allclose(np.abs(X), np.abs(R), rtol=0.01)
        assert np.abs(np.angle(X / R)).max() < math.radians(1.0)


# ------------------------------------------------------------------ bad input, one sentence each
def test_bad_input_gets_one_sentence():
    with pytest.raises(ValueError, match="the dof 'sway' is named twice"):
        CoupledModel(("sway", "sway", "roll"), mass=np.eye(3), added_mass=np.zeros((3, 3)), stiffness=np.eye(3),
                     displacement=1.0)
    with pytest.raises(ValueError, match=r"stiffness must be a 2 x 2 matrix over sway, roll, got shape \(3,\)"):
        CoupledModel(("sway", "roll"), mass=np.eye(2), added_mass=np.zeros((2, 2)), stiffness=[1.0, 2.0, 3.0],
                     displacement=1.0)
    with pytest.raises(ValueError, match="the memory's order must be at least 1"):
        fit_kernel(np.linspace(0.1, 2, 10), np.ones(10), np.ones(10), min_order=0)
    with pytest.raises(ValueError, match="the memory's order must be at least 1"):
        Memory.fit(np.linspace(0.1, 2, 10), np.ones((10, 1, 1)), np.ones((10, 1, 1)), np.zeros((1, 1)), ("roll",),
                   min_order=0)
    with pytest.raises(ValueError, match="keep roll among the free dofs"):
        CoupledModel(("sway",), mass=np.eye(1), added_mass=np.zeros((1, 1)), stiffness=np.eye(1), displacement=1.0)
    m = sway_roll()
    with pytest.raises(ValueError, match="x0 names 'heave', which is not a free dof"):
        simulate(m, x0={"heave": 0.1}, t_span=(0, 1))
    with pytest.raises(ValueError, match="the forces act on"):
        other = CoupledModel(("roll",), mass=[[1.0]], added_mass=[[0.0]], stiffness=[[1.0]], displacement=1.0)
        simulate(m, other.roll_moment(1.0, 1.0), t_span=(0, 1))
    with pytest.raises(ValueError, match="carries no wave excitation"):
        m.regular_wave(0.1, 1.0)
    assert isinstance(m.roll_moment(1.0, 1.0), HarmonicForces)
    from shiproll.hull import Hull, cummins_model

    box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(4, 2, 2))
    with pytest.raises(ValueError, match=r"springs must be a \{dof: value\} dict or a 3 x 3 matrix over sway, heave, "
                                         r"roll; got shape \(2, 2\)"):
        cummins_model(box, kg=1.0, kxx=1.6, springs=np.eye(2), progress=False)
    with pytest.raises(ValueError, match="the dof 'sway' is named twice"):
        cummins_model(box, kg=1.0, kxx=1.6, free=("sway", "sway", "roll"), progress=False)


def test_herm_sweep_of_a_coupled_model_equals_the_impedance_solution():
    """The resonance tools on a coupled model: roll and sway fundamentals and the roll lag through 90 degrees."""
    from shiproll.resonance import herm_sweep

    m = sway_roll()
    w = m.natural_roll_frequency * np.array([0.85, 1.0, 1.15])
    ds = herm_sweep(m, w, 0.05, direction="up", capsize_angle=False)
    assert ds.attrs["model"] == "coupled: sway roll"
    for k, wk in enumerate(w):
        f = m.roll_moment(0.05 * m.effective_roll_inertia, wk)
        X = np.linalg.solve(-wk**2 * m.inertia - 1j * wk * m.damping + m.stiffness, f.amplitude[0])
        assert float(ds.roll_amplitude[k]) == pytest.approx(abs(X[1]), rel=1e-5)
        assert float(ds.sway_amplitude[k]) == pytest.approx(abs(X[0]), rel=1e-4)
        # x = Re(X exp(-i w t)) lags the moment Re(F exp(-i w t)) by arg(X / F)
        lag = math.degrees(np.angle(X[1] / f.amplitude[0, 1])) % 360
        assert float(ds.phase_shift[k]) == pytest.approx(lag, abs=0.05)
    assert float(ds.phase_shift[0]) < 90 < float(ds.phase_shift[2])
    assert ds.sway_amplitude.attrs["units"] == "m"
    with pytest.raises(ValueError, match="a coupled model meets waves on every dof"):
        from shiproll.waves import TrueSlope

        herm_sweep(m, w, 0.1, wave_moment=TrueSlope(1.0, 1.0))


@pytest.mark.slow
@pytest.mark.parametrize("free", [("sway", "heave", "roll", "yaw"), ("surge", "sway", "heave", "roll", "pitch", "yaw")])
def test_linear_limit_in_oblique_waves_equals_the_frequency_domain_raos(tmp_path, free):
    """Oblique waves (60 deg off the bow quarter): every free dof's steady amplitude and phase within 1 %."""
    from shiproll.hull import Hull, cummins_model
    from shiproll.hull.seakeeping import hydrodynamics, hydrostatic_stiffness, mass_matrix, solve_motions

    logging.getLogger("capytaine").setLevel(logging.ERROR)
    box = Hull.box(10.0, 4.0, 3.0, draught=1.0, n=(10, 6, 4))
    om = np.linspace(0.1, 3.6, 36)
    heading = math.radians(120.0)
    inertia = dict(kxx=1.6, kyy=2.9, kzz=3.0)
    m = cummins_model(box, kg=1.0, free=free, omegas=om, heading=heading, damping="none", lid=True, cache_dir=tmp_path,
                      progress=False, tol=0.003, max_order=20, **inertia)
    hydro = hydrodynamics(box, om, kg=1.0, dofs=m.dofs, heading=heading, lid=True, cache_dir=tmp_path, progress=False)
    r = m.roll_index
    b_roll = np.zeros((len(free), len(free)))
    b_roll[r, r] = 400.0
    lin = replace(m, gz=None, damping=b_roll)
    fd = solve_motions(hydro, mass_matrix(m.displacement, dofs=m.dofs, **inertia),
                       hydrostatic_stiffness(box, kg=1.0, dofs=m.dofs), dampers={"roll": 400.0})
    for w in (om[8], om[14]):
        T = 2 * math.pi / w
        t = np.linspace(290 * T, 300 * T, 1001)
        res = simulate(lin, lin.regular_wave(1e-3, w, heading), t_span=(0.0, t[-1]), t_eval=t, rtol=1e-9, atol=1e-13,
                       capsize_angle=False)
        G = np.column_stack([np.ones_like(t), t, np.cos(w * t), np.sin(w * t)])   # surge, sway, yaw drift: a trend
        co = np.linalg.lstsq(G, res.x.T, rcond=None)[0]
        X = (co[2] + 1j * co[3]) / 1e-3
        R = fd.rao.sel(omega=w, wave_heading=heading).values
        big = np.abs(R) > 1e-3 * np.abs(R).max()          # dofs the wave moves at all
        np.testing.assert_allclose(np.abs(X[big]), np.abs(R[big]), rtol=0.01)
        assert np.abs(np.angle(X[big] / R[big])).max() < math.radians(1.0)


# ------------------------------------------------------------------ the model as a file, and the coupled scenario
def test_a_model_from_the_hull_travels_as_a_file(box_model, tmp_path):
    """Matrices, memory (poles, residues), GZ and excitation written and read back: the same run, bit for bit."""
    box, om, cache, m = box_model
    back = CoupledModel.from_netcdf(m.to_netcdf(tmp_path / "box.nc"))
    assert back.dofs == m.dofs and back.memory.order == m.memory.order
    f0, f1 = m.regular_wave(0.05, 1.5), back.regular_wave(0.05, 1.5)
    np.testing.assert_array_equal(f0.amplitude, f1.amplitude)
    kw = dict(t_span=(0.0, 30.0), t_eval=np.linspace(0.0, 30.0, 301), capsize_angle=False)
    np.testing.assert_array_equal(simulate(m, f0, **kw).x, simulate(back, f1, **kw).x)
    import xarray as xr

    with xr.open_dataset(tmp_path / "box.nc", engine="h5netcdf") as ds:
        assert all("units" in ds[v].attrs and "long_name" in ds[v].attrs for v in ds.data_vars)


def test_shiproll_simulate_runs_a_coupled_scenario(tmp_path):
    from typer.testing import CliRunner

    from shiproll.cli import app

    sway_roll(friction_moment=5.0).to_netcdf(tmp_path / "sway_roll.nc")
    (tmp_path / "herm.toml").write_text('''name = "sway and roll under a roll moment"
[coupled]
model = "sway_roll.nc"
initial = { sway = 0.01 }
[[coupled.roll_moment]]
amplitude = 300.0
omega = 2.0
[barrier]
angle_deg = -3
restitution = 0.7
[simulation]
t_end = 30.0
output_step = 0.05
capsize_angle_deg = 80
''')
    out = tmp_path / "out"
    res = CliRunner().invoke(app, ["simulate", str(tmp_path / "herm.toml"), "-o", str(out)])
    assert res.exit_code == 0, res.output
    import json

    import xarray as xr

    summary = json.loads((out / "summary.json").read_text())
    assert summary["dofs"] == "sway roll" and summary["impacts"] > 5 and summary["max_abs_sway"] > 0.0
    assert (out / "motions.png").is_file()
    with xr.open_dataset(out / "result.nc", engine="h5netcdf") as ds:
        assert ds.sway.attrs["units"] == "m" and ds.roll_angle.attrs["units"] == "rad"
        assert float(ds.sway[0]) == 0.01
    (tmp_path / "bad.toml").write_text('[coupled]\nmodel = "sway_roll.nc"\n[model]\nomega_n = 1.0\n'
                                       '[simulation]\nt_end = 1.0\n')
    bad = CliRunner().invoke(app, ["simulate", str(tmp_path / "bad.toml"), "-o", str(out)])
    assert bad.exit_code != 0 and "give exactly one of [model] (roll alone) and [coupled]" in bad.output


@pytest.mark.slow
def test_shiproll_hull_writes_the_coupled_model_and_its_scenario(tmp_path, monkeypatch):
    """``shiproll hull --coupled``: the model file and a [coupled] scenario that shiproll simulate runs."""
    import meshio
    from typer.testing import CliRunner

    from shiproll.cli import app
    from shiproll.hull.generators import box_mesh
    from shiproll.hull.mesh import triangulate

    logging.getLogger("capytaine").setLevel(logging.ERROR)
    monkeypatch.setenv("SHIPROLL_CACHE", str(tmp_path / "cache"))
    v, f = box_mesh(10.0, 4.0, 3.0, (8, 4, 3))
    mesh = tmp_path / "box.stl"
    meshio.write_points_cells(str(mesh), v, [("triangle", triangulate(f, v))], binary=True)
    out = tmp_path / "hull"
    res = CliRunner().invoke(app, ["hull", str(mesh), "--draught", "1.0", "--kg", "1.0", "--kxx", "1.6", "--coupled",
                                   "--no-refine", "--wave-amplitude", "0.02", "-o", str(out)])
    assert res.exit_code == 0, res.output
    assert "memory states" in res.output and (out / "coupled_model.nc").is_file()
    m = CoupledModel.from_netcdf(out / "coupled_model.nc")
    assert m.dofs == ("sway", "heave", "roll") and m.memory.order > 0
    sim = CliRunner().invoke(app, ["simulate", str(out / "coupled.toml"), "-o", str(tmp_path / "run"), "--t-end",
                                   "20"])
    assert sim.exit_code == 0, sim.output


@pytest.mark.slow
def test_the_readme_kvlcc2_herm_figures():
    """The README's KVLCC2 sweep (examples/kvlcc2_herm_coupled.py): peaks, the 90 deg crossing, sway and yaw."""
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "examples" / "kvlcc2_herm_coupled.py"
    spec = importlib.util.spec_from_file_location("kvlcc2_herm_coupled", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    cds, sds, model = mod.sweep()
    i, j = int(np.nanargmax(cds.roll_amplitude.values)), int(np.nanargmax(sds.roll_amplitude.values))
    assert math.degrees(float(cds.roll_amplitude[i])) == pytest.approx(2.63, abs=0.005)
    assert math.degrees(float(sds.roll_amplitude[j])) == pytest.approx(2.57, abs=0.005)
    w = cds.omega.values
    k = int(np.flatnonzero(cds.phase_shift.values > 90.0)[0])
    assert w[k - 1] == pytest.approx(2.448, abs=5e-4) and w[k] == pytest.approx(2.460, abs=5e-4)
    assert float(sds.phase_shift[k - 1]) > 90.0           # roll alone passes 90 deg just below
    assert 1e3 * float(cds.sway_amplitude[i]) == pytest.approx(0.46, abs=0.005)
    assert math.degrees(float(cds.yaw_amplitude[i])) == pytest.approx(0.029, abs=0.0005)
    report = model.memory.report()
    for pair in ("roll-roll", "sway-roll", "roll-sway", "roll-yaw", "yaw-roll"):
        assert float(report.memory_fit_error.sel(pair=pair)) < 0.005, pair


def test_parametric_roll_alone_equals_the_engine_with_the_same_modulation():
    """A restoring modulation (the Mathieu equation inside its first tongue) through the coupled integrator."""
    model = sr.RollModel(1.0, zeta=0.02)
    mod = sr.RestoringModulation(2.0, [[0.0, 0.3]])
    t = np.linspace(0.0, 80.0, 801)
    ref = sr.simulate(model, mod, y0=(1e-3, 0.0), t_span=(0.0, 80.0), t_eval=t, rtol=RTOL, atol=ATOL,
                      scheme="dopri5", capsize_angle=False)
    cm = roll_only(model)
    got = simulate(cm, modulation=mod, x0=[1e-3], t_span=(0.0, 80.0), t_eval=t, rtol=RTOL, atol=ATOL,
                   capsize_angle=False)
    assert abs(ref.phi[-1]) > 1e-2                      # it grows
    np.testing.assert_allclose(got.phi, ref.phi, rtol=0, atol=1e-10)
    with pytest.raises(TypeError, match="modulation must be a shiproll.RestoringModulation"):
        simulate(cm, modulation="waves", t_span=(0.0, 1.0))


def test_a_steady_beam_wind_heels_and_pushes_the_ship_to_its_static_offsets():
    """Wind from port: sway on its spring settles at -F / k, roll at F h / C44 (a diagonal system)."""
    from shiproll.seaway import Wind

    m = sway_roll()
    wind = Wind(speed=5.0, area=2.0, lever=1.0, gusts=False)
    force = wind.steady_moment / wind.lever                    # N, 0.5 rho_air C A U^2
    f = m.wind_forces(wind, height=0.5)
    res = simulate(m, f, t_span=(0.0, 900.0), t_eval=[900.0], capsize_angle=False, rtol=1e-10, atol=1e-13)
    assert res.position("sway")[-1] == pytest.approx(-force / 300.0, rel=1e-5)
    assert res.phi[-1] == pytest.approx(force * 0.5 / 4000.0, rel=1e-5)
    gusty = m.wind_forces(Wind(speed=5.0, area=2.0, lever=1.0, n_components=32), height=0.5, seed=3)
    t = np.linspace(0.0, 2000.0, 200001)
    np.testing.assert_allclose(gusty.at(t).mean(axis=0), [-force, 0.5 * force], rtol=0.05)
    assert np.std(gusty.at(t)[:, 1]) > 0.01 * force
    with pytest.raises(ValueError, match="height"):
        m.wind_forces(wind, height=float("nan"))
