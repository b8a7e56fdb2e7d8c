"""The adaptive ensemble variant (the core simulator per trajectory) against sr.simulate."""

from test_ensemble_kernel import check_against_core


def test_adaptive_sections_agree_with_the_core_simulator_per_trajectory():
    check_against_core("adaptive")
