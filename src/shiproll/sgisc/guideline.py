"""What of the second-generation intact stability criteria the sources available here gave, and what not.

The interim guidelines (MSC.1/Circ.1627, with the explanatory notes MSC.1/Circ.1652) were searched for in the
stored public material this package was written with. Only the application clause of the dead-ship condition
came back from the circular (:data:`FOUND`), with the IS Code weather criterion (A.749(18) 3.2.2) and its
roll-back formula (46 CFR 28.575); the formulas, constants and tables of the parametric-roll levels 1 and 2,
of dead-ship levels 1 and 2, and the factor tables of the weather criterion did not
(:data:`NOT_FOUND`). The procedures of :mod:`shiproll.sgisc` therefore take every such number as an argument
and name each one that is missing in their report as ``not found: ...``, instead of inventing it.
"""

from __future__ import annotations

CIRCULAR = "MSC.1/Circ.1627 (interim guidelines, 2020), explanatory notes MSC.1/Circ.1652 (2023)"

FOUND: dict[str, tuple[str, str]] = {
    "dead_ship_application": (
        "dead-ship condition: applies to all ships except ships with an extended low weather deck; a loading "
        "condition that meets the level 1 criteria (2.2.2) is not vulnerable, otherwise level 2 (2.2.3) follows",
        "MSC.1/Circ.1627 annex 2.2.1.1-2.2.1.2, https://www.imorules.com/GUID-E800EC4C-3133-4827-8223-0333D80E5DF2.html"),
    "dead_ship_level2_alone": (
        "dead-ship condition: level 2 (2.2.3) may be assessed without level 1 first; direct stability assessment "
        "(chapter 3) or operational limitations (chapter 4) are the alternatives",
        "MSC.1/Circ.1627 annex 2.2.1.3-2.2.1.4, https://www.imorules.com/GUID-E800EC4C-3133-4827-8223-0333D80E5DF2.html"),
    "direct_assessment_failure": (
        "direct stability assessment (not levels 1 and 2): failure is a roll beyond 40 deg, the angle of vanishing "
        "stability or of submergence of unprotected openings in calm water, whichever is less, or a lateral "
        "acceleration beyond 9.81 m/s^2 where people may be; safety level: an average failure rate of at most "
        "2.6e-3 per ship per year",
        "MSC.1/Circ.1627 annex 3.1.2 and 3.2.1, https://www.imorules.com/GUID-BF103A7C-5B05-49A7-9DBA-04256893EA96.html"),
    "weather_criterion": (
        "IS Code weather criterion (severe wind and rolling): steady wind lever lw1 = P A Z / (1000 g Delta) [m], "
        "Delta in t, P = 504 Pa (the Administration may reduce it for restricted service), A the projected lateral "
        "area above the waterline [m^2], Z from the centre of A to the centre of the underwater lateral area or "
        "approximately half the draught [m]; gust lever lw2 = 1.5 lw1; both constant over heel; theta0 the heel "
        "under lw1, theta1 the roll to windward from it; theta2 = least of theta_f (downflooding), 50 deg and "
        "theta_c (second intercept of lw2 with GZ); area a between lw2 and GZ from theta0 - theta1 to the first "
        "intercept, area b between GZ and lw2 from there to theta2; area b >= area a",
        "IS Code, resolution A.749(18) 3.2.2 (the same criterion as 2008 IS Code part A 2.3), "
        "https://imorules.com/GUID-3F53B871-EA5D-4D06-92C0-6FDBF1C40BB7.html"),
    "weather_roll_back": (
        "theta1 = 109 k X1 X2 sqrt(r s) [deg], r = 0.73 + 0.6 OG / d (OG = KG - d, G above the waterline positive), "
        "roll period T = 2 C B / sqrt(GM) [s], C = 0.373 + 0.023 (B / d) - 0.043 (L_wl / 100); k = 1.0 for "
        "round-bilged ships without bilge or bar keels and 0.7 for sharp bilges (the keel table not found)",
        "46 CFR 28.575 (US, public domain), https://www.ecfr.gov/current/title-46/section-28.575, and the IS Code"),
}

NOT_FOUND: dict[str, str] = {
    "level1_wave": "the wave of parametric-roll level 1 (its length and height); pass wave_length= and wave_height=",
    "level1_delta_gm": ("the guideline's definition of Delta GM1 from the GM in the wave; used: half the range "
                        "(GM_max - GM_min) / 2 over crest positions evenly spread over one wave length"),
    "level1_simplified": "the simplified (waterplane inertia) method of level 1 and its draughts; not computed",
    "level1_speed": "the speed applicability condition of level 1; the speed is reported, not judged",
    "r_pr": "the level 1 standard R_PR (with its dependence on bilge keels and the midship coefficient); pass r_pr=",
    "level2_cases": "the wave cases of level 2 (checks 1 and 2) and their weights W_i; pass cases=WaveCases(...)",
    "level2_ci": ("the guideline's condition for C_i of level 2 check 1; used: C_i = 1 where the damped Mathieu "
                  "equation of the case is unstable (Floquet) at some speed from 0 to the service speed in head or "
                  "following seas, or where the mean GM in the wave is not positive"),
    "r_pr0": "the level 2 check 1 standard R_PR0; pass r_pr0=",
    "r_pr1": "the level 2 check 2 standard R_PR1; pass r_pr1=",
    "level2_check2": ("the guideline's level 2 check 2 (its sea states from the IACS Rec. 34 scatter diagram and "
                      "their weights, the regular waves equivalent to them, the standard R_PR1)"),
    "check2_rule": ("the guideline's rule for C_i of level 2 check 2 (its speeds, headings, initial heel and roll "
                    "model); used: C_i = 1 where the steady roll of the nonlinear equation with the hull's GZ in the "
                    "wave, from a small heel at rest, passes the roll limit at some speed from 0 to the service speed in head "
                    "or following seas"),
    "check2_limit": "the roll-amplitude limit of level 2 check 2; pass roll_limit= [rad]",
    "dead_ship_level1": ("the dead-ship level 1 criterion of the guideline (2.2.2: whether it is the IS Code weather "
                         "criterion, and with which steepness table); the IS Code weather criterion is computed in "
                         "its place, with the factor s (and X1, X2, k) as arguments"),
    "weather_tables": ("the tables of the factors X1 (over B / d), X2 (over C_B), k (over A_k / (L B), bilge and bar "
                       "keels) and s (over the roll period T) of the weather criterion; pass x1=, x2=, k=, s= read "
                       "from the code (or theta1=)"),
    "weather_theta0": ("the limit on theta0 of the code's footnote to 3.2.2.1.2 (excessive steady heel); theta0 is "
                       "reported, not judged"),
    "dead_ship_level2_wind": ("the wind speed of each sea state of dead-ship level 2 (and the guideline's gust "
                              "spectrum); pass wind_speed= (one value, one per sea state, or a function of Hs, Tz)"),
    "dead_ship_level2_exposure": "the exposure time of dead-ship level 2; pass exposure= [s]",
    "dead_ship_level2_index": ("the guideline's short-term index C_S of dead-ship level 2; used: the counted "
                               "probability of capsize (or of exceeding failure_angle) within the exposure, with its "
                               "Clopper-Pearson interval"),
    "dead_ship_level2_scatter": "the wave scatter diagram of dead-ship level 2 and its weights W_i; pass diagram=",
    "r_ds0": "the dead-ship level 2 standard R_DS0; pass r_ds0=",
}


def not_found(key: str) -> str:
    """The line a report prints for a missing item: ``"not found: ..."``.

    Examples
    --------
    >>> not_found("r_pr")[:40]
    'not found: the level 1 standard R_PR (wi'
    """
    return f"not found: {NOT_FOUND[key]}"
