"""State-space helpers: :func:`ctrb`, :func:`obsv`, :func:`c2d` (C++
include/adrc/design/ctrb.hpp, c2d.hpp).
"""

from . import _adrc
from . import _arrays


def ctrb(A, B):
    """Controllability matrix ``[B, AB, ..., A^{n-1}B]``.

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column

    Returns
    -------
    ndarray, (n, n m)
    """
    A, B = _arrays.ab(A, B)
    return _adrc.ctrb(A, B)


def obsv(A, C):
    """Observability matrix ``[C; CA; ...; CA^{n-1}]``.

    Parameters
    ----------
    A : array_like, (n, n)
    C : array_like, (r, n); a 1-D array is one row

    Returns
    -------
    ndarray, (n r, n)
    """
    A = _arrays.matrix(A, "A", "square")
    return _adrc.obsv(A, _arrays.matrix(C, "C", "row"))


def c2d(A, B, Ts, method="zoh"):
    """Discretize ``x' = A x + B u`` at period ``Ts``.

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column
    Ts : float
        Sample period, > 0.
    method : {'zoh', 'euler'}
        Zero-order hold (one matrix exponential, Van Loan) or forward Euler.

    Returns
    -------
    Ad : ndarray, (n, n)
    Bd : ndarray, (n, m)

    Notes
    -----
    python-control's ``c2d`` takes a system; this takes its matrices.
    """
    A, B = _arrays.ab(A, B)
    return _adrc.c2d(A, B, _arrays.real_scalar(Ts, "Ts"), str(method))

