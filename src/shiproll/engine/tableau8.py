"""Dormand & Prince's 8(5,3) pair with its 7th-order continuous extension (DOP853).

The method of E. Hairer, S. P. Norsett, G. Wanner, "Solving Ordinary Differential Equations I", 2nd ed.,
Springer 1993, section II.10 (code DOP853): twelve stages, an 8th-order solution, error estimates of
orders 5 and 3 combined into one, and three more stages for the dense output. The coefficients are
read from SciPy's copy of Hairer's table (``scipy.integrate`` ships them for its own DOP853), so
the numbers are not typed twice; they are module constants that numba folds into the compiled code.

``A`` (16, 16), ``C`` (16,): all sixteen stages (the last three for the dense output only); ``B`` (12,):
the 8th-order weights; ``E5``, ``E3`` (13,): the error weights (stage 13 is ``f`` at the new point);
``D`` (4, 16): the dense output's higher coefficients.
"""

import numpy as np
from scipy.integrate._ivp import dop853_coefficients as _hairer

A = np.ascontiguousarray(_hairer.A, dtype=np.float64)
C = np.ascontiguousarray(_hairer.C, dtype=np.float64)
B = np.ascontiguousarray(_hairer.B, dtype=np.float64)
E5 = np.ascontiguousarray(_hairer.E5, dtype=np.float64)
E3 = np.ascontiguousarray(_hairer.E3, dtype=np.float64)
D = np.ascontiguousarray(_hairer.D, dtype=np.float64)
STAGES = 12  # stages of a step; stage 12 (0-based) is f at the new point (first same as last)
EXTENDED = 16  # with the three stages of the dense output
