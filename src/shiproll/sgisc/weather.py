"""The IS Code severe wind and rolling criterion (weather criterion), and dead-ship level 1 in its place.

IS Code, resolution A.749(18) 3.2.2 (2008 IS Code part A 2.3), as :data:`~.guideline.FOUND` gives it: the ship
heels under the steady wind lever ``lw1 = P A Z / (g Delta)`` [m] (``Delta`` the displacement mass, so that
``P A Z / (1000 g Delta_t)`` with ``Delta_t`` in tonnes) to ``theta0``, the first intercept of ``lw1`` with GZ;
from there it rolls to windward by ``theta1``; a gust lever ``lw2 = 1.5 lw1`` then acts. With ``theta_r``
the first and ``theta_c`` the second intercept of ``lw2`` with GZ and ``theta2 = min(theta_f, 50 deg, theta_c)``,

    area a = int_{theta0 - theta1}^{theta_r} (lw2 - GZ) dtheta,    area b = int_{theta_r}^{theta2} (GZ - lw2) dtheta

and the criterion is met where ``b >= a``. The levers are constant over heel. The roll-back angle is
``theta1 = 109 k X1 X2 sqrt(r s)`` [deg] with ``r = 0.73 + 0.6 OG / d`` (``OG = KG - d``, G above the waterline
positive); the roll period ``T = 2 C B / sqrt(GM)`` [s], ``C = 0.373 + 0.023 B / d - 0.043 L_wl / 100``,
is reported to read ``s`` from the code's table. The tables of ``X1(B/d)``, ``X2(C_B)``, ``k(A_k / (L B))``
and ``s(T)`` were not found: the factors (or ``theta1`` itself) are arguments.

The GZ curve is the hull's (:meth:`shiproll.hull.Hull.gz_table`, trim free, constant displacement), evaluated
directly at every angle the intercepts and the areas need (Brent's method on the intercepts bracketed on a
1-degree table; Gauss-Legendre quadrature on 1-degree pieces for the areas); to windward
``GZ(-theta) = -GZ(theta)`` (a hull symmetric about its centre plane).
"""

from __future__ import annotations

import math

import numpy as np

from .._metadata import attrs
from .._validation import angle_within, finite_float, nonnegative_float, positive_float
from .guideline import not_found
from .result import NOT_VULNERABLE, VULNERABLE, CriterionResult

from ..constants import G
WIND_PRESSURE = 504.0  # Pa, A.749(18) 3.2.2.2
GUST_FACTOR = 1.5  # lw2 = 1.5 lw1
THETA2_CAP = math.radians(50.0)
GRID_STEP = math.radians(1.0)
SEARCHED = ("MSC.1/Circ.1627 and MSC.1/Circ.1652 (the guideline), IS Code A.749(18) 3.2 and 2008 IS Code part A "
            "2.3, 46 CFR 28.575")
N_GAUSS = 6
TABLE = object()  # a factor to be read from the standard's table


def roll_back_angle(*, k, x1, x2, r, s) -> float:
    """``theta1 = 109 k X1 X2 sqrt(r s)`` [deg], returned in rad.

    Examples
    --------
    >>> round(math.degrees(roll_back_angle(k=1.0, x1=1.0, x2=1.0, r=1.0, s=0.035)), 4)   # 109 sqrt(0.035)
    20.392
    """
    if r * s < 0:
        raise ValueError(f"r s = {r * s:.4g} is negative (r = 0.73 + 0.6 OG / d = {r:.4g}): the roll-back "
                         "formula has no value; check KG and the draught, or give theta1 directly")
    return math.radians(109.0 * k * x1 * x2 * math.sqrt(r * s))


def roll_period_coefficient(beam, draught, waterline_length) -> float:
    """``C = 0.373 + 0.023 (B / d) - 0.043 (L_wl / 100)``.

    Examples
    --------
    >>> round(roll_period_coefficient(20.0, 5.0, 100.0), 4)
    0.422
    """
    return 0.373 + 0.023 * beam / draught - 0.043 * waterline_length / 100.0


class _GZ:
    """GZ of the hull at any heel (rad), odd in the heel, every value straight from the hull."""

    def __init__(self, hull, draught, kg, rho):
        self.hull, self.draught, self.kg, self.rho = hull, draught, kg, rho
        self.calls = 0

    def __call__(self, phi):
        p = np.atleast_1d(np.asarray(phi, float))
        a = np.abs(p)
        if a.max() > math.pi:
            raise ValueError(f"heel {a.max():g} rad is beyond pi")
        self.calls += a.size
        gz = self.hull.gz_table(a, draught=self.draught, kg=self.kg, rho=self.rho, free_trim=True).gz.values
        return np.sign(p) * gz

    def scalar(self, phi):
        return float(self(phi)[0])


def _intercept(gz, grid, values, lever, start, rising):
    """First angle above ``grid[start]`` where GZ crosses ``lever`` upwards (``rising``) or downwards, or None."""
    from scipy.optimize import brentq

    f = values - lever
    for i in range(start, grid.size - 1):
        if (rising and f[i] < 0 <= f[i + 1]) or (not rising and f[i] > 0 >= f[i + 1]):
            if f[i + 1] == 0.0:
                return float(grid[i + 1])
            return float(brentq(lambda x: gz.scalar(x) - lever, grid[i], grid[i + 1], xtol=1e-12, rtol=1e-14))
    return None


def _area(gz, lo, hi, lever, sign):
    """``int_lo^hi sign (GZ - lever) dtheta`` [m rad] by Gauss-Legendre on pieces of at most 1 degree."""
    if hi <= lo:
        return 0.0
    cuts = sorted({lo, hi, *(x for x in (0.0,) if lo < x < hi)})
    edges = []
    for a, b in zip(cuts[:-1], cuts[1:]):
        n = max(1, int(math.ceil((b - a) / GRID_STEP)))
        edges.append(np.linspace(a, b, n + 1))
    edges = np.unique(np.concatenate(edges))
    x, w = np.polynomial.legendre.leggauss(N_GAUSS)
    mid, half = 0.5 * (edges[1:] + edges[:-1]), 0.5 * np.diff(edges)
    nodes = (mid[:, None] + half[:, None] * x[None, :]).ravel()
    weights = (half[:, None] * w[None, :]).ravel()
    return float(sign * np.sum(weights * (gz(nodes) - lever)))


def _checked_angle(name, value, hint="math.radians(...)"):
    return angle_within(name, value, math.pi / 2, hint=hint)


def _inputs(lateral_area, wind_lever, area_centre_height, theta1, x1, x2, k, s, tables=()):
    """Refuse incomplete or mixed input before any hydrostatics is computed."""
    if lateral_area is None:
        what = "the wind lever Z" if wind_lever is not None else "the steady wind lever lw1 = P A Z / (g Delta)"
        raise ValueError(f"{what} needs the lateral area above the waterline: pass lateral_area= in m^2")
    A = positive_float("lateral_area", lateral_area)
    if (wind_lever is None) == (area_centre_height is None):
        raise ValueError("give the wind lever one way: wind_lever= (Z [m], the centre of the lateral area to the "
                         "centre of the underwater lateral area) or area_centre_height= [m above the waterline, "
                         "Z = that + d / 2], not both or neither")
    factors = {"x1": x1, "x2": x2, "k": k, "s": s}
    given = [n for n, v in factors.items() if v is not None]
    if theta1 is None:  # what the standard's tables give is filled in once B / d, C_B and T are known
        factors.update({n: TABLE for n in tables if factors[n] is None})
    if theta1 is not None and given:
        raise ValueError(f"give the roll-back angle one way: theta1= [rad] or the factors x1, x2, k, s, not both "
                         f"(got theta1 and {', '.join(given)})")
    if theta1 is None and any(v is None for v in factors.values()):
        missing = [n for n in factors if factors[n] is None]
        raise ValueError(f"theta1 = 109 k X1 X2 sqrt(r s) needs {', '.join(missing)} (the code's tables of "
                         "X1, X2, k and s were not found: give the tables in a standard file, or read them there "
                         "and pass them), or pass theta1= [rad]")
    if theta1 is not None:
        t1 = finite_float("theta1", theta1)
        if t1 < 0 or t1 > math.pi / 2:
            hint = " and looks like degrees; pass math.radians(...)" if t1 > math.pi / 2 else ""
            raise ValueError(f"theta1={t1:g} rad must lie in [0, pi/2]{hint}")
        return A, None, t1
    return A, {n: v if v is TABLE else positive_float(n, v) for n, v in factors.items()}, None


def _tables(standard, bilge_keel_area, s_fields):
    """``{factor: standard field}`` of the factors the standard's tables give."""
    if standard is None:
        return {}
    out = {n: f for n, f in (("x1", "weather_x1"), ("x2", "weather_x2")) if standard.has(f)}
    if standard.has("weather_k") and bilge_keel_area is not None:
        out["k"] = "weather_k"
    for f in s_fields:
        if standard.has(f):
            out["s"] = f
            break
    return out


def _particulars(hull, kg, draught, waterline_length, rho):
    """Displacement, draught, beam, length, C_B, GM, OG, r, C and the roll period T of the weather criterion."""
    hyd = hull.hydrostatics(draught=draught, rho=rho)  # GM below: a negative one is refused, not warned of
    d = float(hyd.draught)
    gm = float(hyd.km) - kg
    if gm <= 0:
        raise ValueError(f"GM = {gm:.4g} m is not positive at KG = {kg:g} m: the weather criterion needs an upright "
                         "ship with a roll period; lower KG")
    mass, vol = float(hyd.displacement), float(hyd.displacement_volume)
    B = float(hull.at_draught(d).beam if hull.draught != d else hull.beam)
    L = hull.length if waterline_length is None else positive_float("waterline_length", waterline_length)
    og = kg - d  # OG as shiproll.constants defines it: G above the waterline positive
    C = roll_period_coefficient(B, d, L)
    return dict(mass=mass, vol=vol, d=d, B=B, L=L, cb=vol / (L * B * d), gm=gm, og=og, r=0.73 + 0.6 * og / d,
                C=C, T=2.0 * C * B / math.sqrt(gm))


def _tabled_factors(factors, tables, standard, ship, bilge_keel_area):
    """The factors X1, X2, k, s, those marked TABLE read from the standard's tables; ``(factors, read)``."""
    read = {}
    if factors is not None:
        at = {"x1": ship["B"] / ship["d"], "x2": ship["cb"], "s": ship["T"],
              "k": None if bilge_keel_area is None else float(bilge_keel_area) / (ship["L"] * ship["B"])}
        for n, v in factors.items():
            if v is TABLE:
                factors[n] = positive_float(n, standard.lookup(tables[n], at[n]))
                read[n] = (tables[n], at[n])
    return factors, read


def _balance(gz, lw1, lw2, th1, tf):
    """The angles and areas of the criterion on the GZ curve, with its outcome and verdict."""
    grid = np.arange(0.0, math.pi + 0.5 * GRID_STEP, GRID_STEP)
    grid[-1] = math.pi
    table = gz(grid)
    table[0] = 0.0
    down = np.flatnonzero((table[:-1] > 0) & (table[1:] <= 0))
    vanish = _intercept(gz, grid, table, 0.0, 1, rising=False) if down.size else math.pi
    th0 = _intercept(gz, grid, table, lw1, 0, rising=True)
    thr = _intercept(gz, grid, table, lw2, 0, rising=True)
    thc = None if thr is None else _intercept(gz, grid, table, lw2, int(thr // GRID_STEP), rising=False)
    nan = float("nan")
    if th0 is None or thr is None:
        th2 = min(x for x in (tf, THETA2_CAP) if x is not None)
        area_a = area_b = ratio = nan
        weak = "lw1" if th0 is None else "lw2"
        outcome = VULNERABLE
        verdict = (f"{weak} = {lw1 if th0 is None else lw2:.4f} m exceeds the largest GZ ({table.max():.4f} m): the "
                   f"{'steady wind' if th0 is None else 'gust'} capsizes the ship; the criterion is not met")
    else:
        th2 = min(x for x in (tf, THETA2_CAP, thc) if x is not None)
        area_a = _area(gz, th0 - th1, thr, lw2, -1.0)
        area_b = _area(gz, thr, th2, lw2, +1.0) if th2 > thr else 0.0
        ratio = area_b / area_a if area_a > 0 else math.inf
        met = area_b >= area_a
        outcome = NOT_VULNERABLE if met else VULNERABLE
        verdict = (f"area b = {area_b:.5f} {'>=' if met else '<'} area a = {area_a:.5f} m rad "
                   f"(b / a = {ratio:.3f})")
    return dict(grid=grid, table=table, vanish=vanish, th0=th0, thr=thr, thc=thc, th2=th2, area_a=area_a,
                area_b=area_b, ratio=ratio, outcome=outcome, verdict=verdict)


def _deg(x):
    return "none" if x is None or not math.isfinite(x) else f"{math.degrees(x):.3f} deg ({x:.5f} rad)"


def _weather_steps(ship, bal, *, kg, P, A, Z, how_z, lw1, lw2, th1, tf, factors, read, standard, rho,
                   length_given):
    """Every step of the criterion as the report prints it."""
    if factors is None:
        t1_line = ("theta1", f"{_deg(th1)} (given)")
        factor_lines = []
    else:
        t1_line = ("theta1 = 109 k X1 X2 sqrt(r s)", _deg(th1))
        names = {"x1": "X1", "x2": "X2", "k": "k", "s": "s"}
        over = {"x1": "B / d", "x2": "C_B", "k": "A_k / (L B)", "s": "T"}
        factor_lines = [(names[n], f"{factors[n]:.4g} " + (
            f"(the standard's {read[n][0]} at {over[n]} = {read[n][1]:.4g}: {standard.sources[read[n][0]]})"
            if n in read else "(given)")) for n in ("x1", "x2", "k", "s")]
    th0, thr, thc, th2, table, grid = bal["th0"], bal["thr"], bal["thc"], bal["th2"], bal["table"], bal["grid"]
    lim = {"theta_f (downflooding)": tf, "50 deg": THETA2_CAP, "theta_c": thc}
    which = min((v, n) for n, v in lim.items() if v is not None)[1] if (th0 is not None and thr is not None) else ""
    return [("displacement Delta", f"{ship['mass'] / 1000.0:.2f} t ({ship['vol']:.2f} m^3 at rho {rho:g} kg/m^3)"),
            ("draught d", f"{ship['d']:.4f} m"), ("beam B", f"{ship['B']:.4f} m"),
            ("length L_wl", f"{ship['L']:.3f} m ({'given' if length_given else 'the hull length'})"),
            ("block coefficient C_B = V / (L B d)", f"{ship['cb']:.4f}"),
            ("KG", f"{kg:.4f} m"), ("GM", f"{ship['gm']:.4f} m"),
            ("OG = KG - d", f"{ship['og']:.4f} m"), ("r = 0.73 + 0.6 OG / d", f"{ship['r']:.4f}"),
            ("C = 0.373 + 0.023 B / d - 0.043 L_wl / 100", f"{ship['C']:.4f}"),
            ("roll period T = 2 C B / sqrt(GM)", f"{ship['T']:.3f} s"),
            *factor_lines, t1_line,
            ("wind pressure P", f"{P:g} Pa"), ("lateral area A", f"{A:.2f} m^2"), ("lever Z", f"{Z:.4f} m ({how_z})"),
            ("lw1 = P A Z / (1000 g Delta)", f"{lw1:.5f} m"), ("lw2 = 1.5 lw1", f"{lw2:.5f} m"),
            ("GZ", f"largest {table.max():.4f} m at {math.degrees(grid[int(np.argmax(table))]):.0f} deg, "
                   f"vanishing at {_deg(bal['vanish'])}; trim free"),
            ("theta0 (lw1 = GZ)", _deg(th0)),
            ("theta0 - theta1", _deg(None if th0 is None else th0 - th1)),
            ("first intercept of lw2 with GZ", _deg(thr)),
            ("theta_c (second intercept)", _deg(thc)),
            ("theta_f (downflooding)", "not given" if tf is None else _deg(tf)),
            ("theta2 = min(theta_f, 50 deg, theta_c)", f"{_deg(th2)}{f' ({which})' if which else ''}"),
            ("area a", f"{bal['area_a']:.6f} m rad"), ("area b", f"{bal['area_b']:.6f} m rad"),
            ("b / a", f"{bal['ratio']:.4f}")]


def _weather_dataset(ship, bal, *, kg, P, A, Z, lw1, lw2, th1, tf, factors):
    """The criterion's dataset: every number of the report as a scalar with units, GZ over heel."""
    import xarray as xr

    nan = float("nan")
    th0, thr, thc = bal["th0"], bal["thr"], bal["thc"]
    val = {"displacement": ship["mass"], "displacement_volume": ship["vol"], "draught": ship["d"],
           "waterline_beam": ship["B"], "waterline_length": ship["L"], "block_coefficient": ship["cb"], "kg": kg,
           "gm": ship["gm"], "og": ship["og"], "roll_factor_r": ship["r"], "roll_period_coefficient": ship["C"],
           "roll_period": ship["T"], "wind_pressure": P,
           "lateral_area": A, "wind_lever": Z, "steady_wind_heeling_lever": lw1, "gust_wind_heeling_lever": lw2,
           "roll_back_angle": th1, "steady_heel_angle": nan if th0 is None else th0,
           "gust_intercept_angle": nan if thr is None else thr,
           "second_intercept_angle": nan if thc is None else thc,
           "downflooding_angle": nan if tf is None else tf, "limit_angle_theta2": bal["th2"],
           "vanishing_angle": bal["vanish"], "area_a": bal["area_a"], "area_b": bal["area_b"],
           "area_ratio": bal["ratio"]}
    for n in ("x1", "x2", "k", "s"):
        val[f"factor_{n}"] = nan if factors is None else factors[n]
    data = {n: ((), v, attrs(n)) for n, v in val.items()}
    data["gz"] = (("heel_angle",), bal["table"], attrs("gz"))
    return xr.Dataset(data, coords={"heel_angle": ("heel_angle", bal["grid"], attrs("heel_angle"))})


def _weather(hull, *, kg, lateral_area, wind_lever, area_centre_height, theta1, x1, x2, k, s, downflooding_angle,
             draught, waterline_length, wind_pressure, rho, criterion, extra_not_found, standard=None,
             bilge_keel_area=None, s_fields=("weather_s",)):
    if bilge_keel_area is not None:
        bilge_keel_area = nonnegative_float("bilge_keel_area", bilge_keel_area)
    tables = _tables(standard, bilge_keel_area, s_fields)
    A, factors, t1_given = _inputs(lateral_area, wind_lever, area_centre_height, theta1, x1, x2, k, s, tables)
    kg = finite_float("kg", kg)
    P = positive_float("wind_pressure", wind_pressure)
    tf = None if downflooding_angle is None else _checked_angle("downflooding_angle", downflooding_angle)
    ship = _particulars(hull, kg, draught, waterline_length, rho)
    Z = positive_float("wind_lever", wind_lever) if wind_lever is not None else (
        finite_float("area_centre_height", area_centre_height) + 0.5 * ship["d"])
    if Z <= 0:
        raise ValueError(f"Z = area_centre_height + d / 2 = {Z:.4g} m is not positive; the centre of the lateral "
                         "area lies too far below the waterline")
    lw1 = P * A * Z / (G * ship["mass"])
    lw2 = GUST_FACTOR * lw1
    factors, read = _tabled_factors(factors, tables, standard, ship, bilge_keel_area)
    th1 = t1_given if t1_given is not None else roll_back_angle(r=ship["r"], **factors)
    gz = _GZ(hull, ship["d"], kg, rho)
    bal = _balance(gz, lw1, lw2, th1, tf)
    how_z = ("given" if wind_lever is not None else
             f"area centre {float(area_centre_height):.3f} m above the waterline + d / 2")
    common = dict(kg=kg, P=P, A=A, Z=Z, lw1=lw1, lw2=lw2, th1=th1, tf=tf, factors=factors)
    steps = _weather_steps(ship, bal, how_z=how_z, read=read, standard=standard, rho=rho,
                           length_given=waterline_length is not None, **common)
    nf = list(extra_not_found)
    nf.append(not_found("weather_theta0"))
    ds = _weather_dataset(ship, bal, **common)
    ds.attrs.update(criterion=criterion, outcome=bal["outcome"], hull=str(hull.name), free_trim=1,
                    source="IS Code A.749(18) 3.2.2 (2008 IS Code part A 2.3)", gz_evaluations=gz.calls)
    return CriterionResult(criterion, ds, steps, bal["outcome"], bal["verdict"], nf, searched=SEARCHED)


_PARAMS = """
    Parameters
    ----------
    hull : shiproll.hull.Hull
        The hull; GZ comes from it (trim free), symmetric about its centre plane.
    kg : float
        Height of G above the keel [m].
    lateral_area : float
        Projected lateral area ``A`` of the ship (and deck cargo) above the waterline [m^2].
    wind_lever : float, optional
        ``Z`` [m]: from the centre of ``A`` to the centre of the underwater lateral area.
    area_centre_height : float, optional
        Instead of ``wind_lever``: the height of the centre of ``A`` above the waterline [m];
        ``Z = area_centre_height + d / 2`` (the code's "approximately one half the draught").
    theta1 : float, optional
        Roll-back angle to windward [rad]; or all of ``x1, x2, k, s``.
    x1, x2, k, s : float, optional
        The code's factors ``X1(B/d)``, ``X2(C_B)``, ``k`` and ``s(T)`` [1] (its tables were not found: read
        them there; the report gives ``B/d``, ``C_B`` and ``T`` to read them with).
    downflooding_angle : float, optional
        ``theta_f`` [rad]; without it ``theta2`` is the lesser of 50 deg and ``theta_c``.
    standard : shiproll.sgisc.Standard, optional
        Its tables give the factors not passed: X1 at ``B/d``, X2 at ``C_B``, s at ``T`` (dead-ship level 1 takes
        the standard's ``dead_ship_level1_s`` before ``weather_s``) and k at ``A_k / (L B)`` where
        ``bilge_keel_area`` is given.
    bilge_keel_area : float, optional
        Total bilge-keel area ``A_k`` [m^2] (0 without bilge keels) to read k from the standard's table.
    draught : float, optional
        Upright draught [m]; default the hull's.
    waterline_length : float, optional
        ``L_wl`` [m] of the roll-period coefficient and of ``C_B``; default ``hull.length`` (the Lpp where given).
    wind_pressure : float
        ``P`` [Pa], 504 by the code (which lets the Administration reduce it for restricted service).
    rho : float
        Water density [kg/m^3].
"""


def weather_criterion(hull, *, kg, lateral_area=None, wind_lever=None, area_centre_height=None, theta1=None,
                      x1=None, x2=None, k=None, s=None, downflooding_angle=None, draught=None, waterline_length=None,
                      wind_pressure=WIND_PRESSURE, rho=1025.0, standard=None, bilge_keel_area=None):
    """The IS Code severe wind and rolling criterion: area ``b`` against area ``a``, every step reported.
    {params}
    Returns
    -------
    CriterionResult
        ``outcome`` ``"not vulnerable"`` where ``b >= a`` (the criterion is met), else ``"vulnerable"``;
        ``dataset`` with every intermediate scalar (``steady_wind_heeling_lever``, ``steady_heel_angle``,
        ``roll_back_angle``, ``gust_intercept_angle``, ``second_intercept_angle``, ``limit_angle_theta2``,
        ``area_a``, ``area_b``, ``area_ratio``, ...) and ``gz`` over ``heel_angle`` (1-degree table).

    Examples
    --------
    >>> import math
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(length=100.0, beam=20.0, depth=12.0, n=(2, 1, 1))
    >>> res = weather_criterion(box, kg=6.0, draught=5.0, lateral_area=700.0, wind_lever=9.5,
    ...                         theta1=math.radians(20.0))
    >>> res.outcome, round(float(res.dataset.steady_wind_heeling_lever), 5)   # 504 * 700 * 9.5 / (9.81 * 1.025e7)
    ('not vulnerable', 0.03333)
    """
    return _weather(hull, kg=kg, lateral_area=lateral_area, wind_lever=wind_lever,
                    area_centre_height=area_centre_height, theta1=theta1, x1=x1, x2=x2, k=k, s=s,
                    downflooding_angle=downflooding_angle, draught=draught, waterline_length=waterline_length,
                    wind_pressure=wind_pressure, rho=rho, criterion="IS Code weather criterion", extra_not_found=[],
                    standard=standard, bilge_keel_area=bilge_keel_area)


def dead_ship_level1(hull, *, kg, lateral_area=None, wind_lever=None, area_centre_height=None, theta1=None,
                     x1=None, x2=None, k=None, s=None, downflooding_angle=None, draught=None, waterline_length=None,
                     wind_pressure=WIND_PRESSURE, rho=1025.0, standard=None, bilge_keel_area=None):
    """Dead-ship condition, level 1: the guideline's criterion was not found; the IS Code weather criterion is
    computed in its place (with the steepness factor ``s`` and the other factors as arguments).
    {params}
    Returns
    -------
    CriterionResult
        As :func:`weather_criterion`, named ``"dead-ship condition, level 1"``, with the line saying that the
        guideline's level 1 was not found among its ``not_found``.

    Examples
    --------
    >>> import math
    >>> from shiproll.hull import Hull
    >>> box = Hull.box(length=100.0, beam=20.0, depth=12.0, n=(2, 1, 1))
    >>> res = dead_ship_level1(box, kg=6.0, draught=5.0, lateral_area=700.0, wind_lever=9.5,
    ...                        x1=1.0, x2=1.0, k=1.0, s=0.035)
    >>> res.outcome
    'not vulnerable'
    """
    return _weather(hull, kg=kg, lateral_area=lateral_area, wind_lever=wind_lever,
                    area_centre_height=area_centre_height, theta1=theta1, x1=x1, x2=x2, k=k, s=s,
                    downflooding_angle=downflooding_angle, draught=draught, waterline_length=waterline_length,
                    wind_pressure=wind_pressure, rho=rho, criterion="dead-ship condition, level 1",
                    extra_not_found=[not_found("dead_ship_level1")], standard=standard,
                    bilge_keel_area=bilge_keel_area, s_fields=("dead_ship_level1_s", "weather_s"))


weather_criterion.__doc__ = weather_criterion.__doc__.replace("{params}", _PARAMS)
dead_ship_level1.__doc__ = dead_ship_level1.__doc__.replace("{params}", _PARAMS)
