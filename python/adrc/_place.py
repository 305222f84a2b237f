"""Pole placement: :func:`place`, :func:`place_result`, :func:`acker` and the
bandwidth parametrization :func:`bandwidth_poles` (C++
include/adrc/design/place.hpp, observer.hpp; docs/place.md).
"""

from . import _adrc
from . import _arrays

place_result = _adrc.place_result  # PlaceResult: K, poles, pole_error, cond, method (docs/place.md)


def place(A, B, p):
    """Pole placement, ``eig(A - B K) = p``.

    One input: SLICOT SB01BD (the gain is unique). Several inputs: the robust
    eigenstructure assignment of Kautsky, Nichols & Van Dooren (method 0,
    which maximizes the conditioning of the closed-loop eigenvectors) and
    SB01BD both run, and the result with the better verified accuracy is
    returned; :func:`place_result` also gives the achieved poles, the
    eigenvector condition number and the method (docs/place.md).

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column
    p : array_like, (n,)
        Desired poles; complex ones in conjugate pairs. Repeated poles are
        allowed (unlike ``scipy.signal.place_poles``).

    Returns
    -------
    K : ndarray, (m, n)

    Raises
    ------
    DesignError
        Uncontrollable pair, poles not closed under conjugation, or the
        placed poles not matched (tolerance ``kPlaceRtol``, place.hpp).
    """
    A, B = _arrays.ab(A, B)
    return _adrc.place(A, B, _arrays.complex_vector(p, "p"))


def acker(A, B, p):
    """Pole placement by Ackermann's formula (SISO).

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, 1) or (n,)
    p : array_like, (n,)

    Returns
    -------
    K : ndarray, (1, n)

    Raises
    ------
    DesignError
    """
    A, B = _arrays.ab(A, B)
    return _adrc.acker(A, B, _arrays.complex_vector(p, "p"))



def bandwidth_poles(omega_o, count):
    """Observer poles all at ``-omega_o`` (bandwidth parametrization, Gao 2003).

    Parameters
    ----------
    omega_o : float
        Observer bandwidth, > 0.
    count : int
        Number of poles (n + q for the ESO).

    Returns
    -------
    ndarray, (count,), complex
    """
    return _adrc.bandwidth_poles(_arrays.real_scalar(omega_o, "omega_o"), int(count))

