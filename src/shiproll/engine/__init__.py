"""The compiled engine: physics functions, the Dormand-Prince scheme, events and the integrator.

``physics`` holds the model as small compiled functions shared by every kernel of the package;
``rk`` and ``events`` the scheme; ``integrate`` the event-driven loop of one trajectory; ``pack``
turns the public objects into arrays; ``evaluate`` gives vectorised Python access to the physics.

For developers
--------------
The rules of contact and friction (the impact law, the end of chattering, Filippov's rule at rest, the
release of a stick) live once, in :mod:`.contact`, and every integrator of the package calls them; the
tableau of the scheme is :mod:`.tableau`. The engine imports no description class: :mod:`.pack` turns them into
arrays at the boundary.
"""

from .._numba_cache import ensure_fresh as _ensure_fresh

_ensure_fresh()
