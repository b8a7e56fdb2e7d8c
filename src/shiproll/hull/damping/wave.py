"""Wave (radiation) roll damping and its forward-speed correction (Ikeda, Himeno & Tanaka 1978).

The zero-speed wave damping ``B_W0`` comes from the BEM (``wave_damping=``). At speed ``U``::

    B_W / B_W0 = 0.5 [ (A2 + 1) + (A2 - 1) tanh(20 (Omega - 0.3)) + (2 A1 - A2 - 1) exp(-150 (Omega - 0.25)^2) ]
    Omega = omega U / g,  zeta_d = omega^2 d / g,
    A1 = 1 + zeta_d^(-1.2) exp(-2 zeta_d),  A2 = 0.5 + zeta_d^(-1) exp(-2 zeta_d)

The first term is ``(A2 + 1)``: with it the ratio is 1 at zero speed and tends to ``A2`` at high speed, as the
paper's curves do; transcriptions with ``(A1 + 1)`` do not return 1 at ``U = 0``.
"""

from __future__ import annotations

import math
from ...constants import G


def wave_speed_factor(omega, speed, draught, g=G) -> float:
    """``B_W(U) / B_W(0)`` of Ikeda, Himeno & Tanaka (1978)."""
    if speed == 0.0:
        return 1.0
    big_omega = omega * speed / g
    zeta_d = omega ** 2 * draught / g
    a1 = 1.0 + zeta_d ** -1.2 * math.exp(-2.0 * zeta_d)
    a2 = 0.5 + zeta_d ** -1.0 * math.exp(-2.0 * zeta_d)
    return 0.5 * ((a2 + 1.0) + (a2 - 1.0) * math.tanh(20.0 * (big_omega - 0.3))
                  + (2.0 * a1 - a2 - 1.0) * math.exp(-150.0 * (big_omega - 0.25) ** 2))
