"""Riccati equations and linear-quadratic regulators: :func:`care`,
:func:`dare`, :func:`lqr`, :func:`dlqr` (C++ include/adrc/design/care.hpp,
lqr.hpp), with python-control's names and conventions.
"""

import numpy as _np

from . import _adrc
from . import _arrays


def _riccati(solve, A, B, Q, R, return_residual):
    A, B = _arrays.ab(A, B)
    Q = _arrays.matrix(Q, "Q", "square")
    R = _np.eye(B.shape[1]) if R is None else _arrays.matrix(R, "R", "square")
    X, L, G, res = solve(A, B, Q, R)
    return (X, L, G, res) if return_residual else (X, L, G)


def care(A, B, Q, R=None, *, return_residual=False):
    """Solve the continuous algebraic Riccati equation (eq. 8 of the paper).

    ``A'X + XA - XBR^{-1}B'X + Q = 0``, by SLICOT SB02OD with Newton
    refinement; the solution is verified (residual, symmetry, Hurwitz closed
    loop) before it is returned (C++: ``adrc::design::care``,
    include/adrc/design/care.hpp).

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column
    Q : array_like, (n, n), symmetric; indefinite is allowed (scipy's
        ``solve_continuous_are``, MATLAB's ``icare``): the equation is solved
        whenever a stabilizing solution exists
    R : array_like, (m, m) or scalar, symmetric positive definite; default identity
    return_residual : bool, optional
        Also return the relative Riccati residual.

    Returns
    -------
    X : ndarray, (n, n)
        The stabilizing solution.
    L : ndarray, (n,), complex
        Closed-loop eigenvalues, eig(A - B G).
    G : ndarray, (m, n)
        The gain R^{-1} B' X.
    residual : float
        Only if ``return_residual``.

    Raises
    ------
    DesignError
        Q not symmetric, R not PD, no stabilizing solution (e.g. (A, B) not
        stabilizable, or Hamiltonian eigenvalues on the imaginary axis), or a
        check failed.

    Notes
    -----
    python-control's ``care`` returns the same triple ``(X, L, G)``.
    """
    return _riccati(_adrc.care, A, B, Q, R, return_residual)


def dare(A, B, Q, R=None, *, return_residual=False):
    """Solve the discrete algebraic Riccati equation.

    ``A'XA - X - A'XB(R + B'XB)^{-1}B'XA + Q = 0`` (C++:
    ``adrc::design::dare``, include/adrc/design/care.hpp).

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column
    Q : array_like, (n, n), symmetric; indefinite is allowed (scipy's
        ``solve_discrete_are``): solved whenever a stabilizing solution exists
    R : array_like, (m, m) or scalar, symmetric positive definite; default identity
    return_residual : bool, optional

    Returns
    -------
    X : ndarray, (n, n)
    L : ndarray, (n,), complex
        Closed-loop eigenvalues, eig(A - B G), inside the unit circle.
    G : ndarray, (m, n)
        The gain (R + B'XB)^{-1} B'XA.
    residual : float
        Only if ``return_residual``.

    Raises
    ------
    DesignError
    """
    return _riccati(_adrc.dare, A, B, Q, R, return_residual)


def lqr(*args):
    """Linear-quadratic regulator, ``u = -K x`` (eq. 8: ``K = R^{-1} B' P``).

    ``K, P, poles = lqr(A, B, Q, R)`` or ``lqr(sys, Q, R)`` for any object with
    ``A`` and ``B`` attributes (a python-control ``StateSpace``). C++:
    ``adrc::design::lqr`` (include/adrc/design/lqr.hpp).

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column (SISO)
    Q : array_like, (n, n), symmetric positive semidefinite (the LQ cost
        needs it: an indefinite Q is refused, naming its smallest eigenvalue;
        :func:`care` solves the Riccati equation of any symmetric Q)
    R : array_like, (m, m) or scalar, symmetric positive definite

    Returns
    -------
    K : ndarray, (m, n)
        State-feedback gain.
    P : ndarray, (n, n)
        Solution of the CARE.
    poles : ndarray, (n,), complex
        eig(A - B K).

    Raises
    ------
    DesignError
        With the C++ message, e.g. R not positive definite.

    Examples
    --------
    >>> import numpy as np, adrc
    >>> K, P, E = adrc.lqr([[0, 1], [1/40, 1/40]], [0, 10], np.diag([20, 1]), 100)
    >>> np.round(K, 4)
    array([[0.4497, 0.3186]])
    """
    A, B, Q, R = _arrays.split_sys("lqr", args, 4)
    A, B = _arrays.ab(A, B)
    K, P, E, _ = _adrc.lqr(A, B, _arrays.matrix(Q, "Q", "square"), _arrays.matrix(R, "R", "square"))
    return K, P, E


def dlqr(*args):
    """Discrete linear-quadratic regulator, ``u[k] = -K x[k]``.

    ``K = (R + B'PB)^{-1} B'PA`` from the DARE; ``dlqr(A, B, Q, R)`` or
    ``dlqr(sys, Q, R)``. C++: ``adrc::design::dlqr``.

    Parameters
    ----------
    A : array_like, (n, n)
    B : array_like, (n, m); a 1-D array is one column
    Q : array_like, (n, n)
    R : array_like, (m, m) or scalar

    Returns
    -------
    K : ndarray, (m, n)
    P : ndarray, (n, n)
    poles : ndarray, (n,), complex
        eig(A - B K), inside the unit circle.

    Raises
    ------
    DesignError
    """
    A, B, Q, R = _arrays.split_sys("dlqr", args, 4)
    A, B = _arrays.ab(A, B)
    K, P, E, _ = _adrc.dlqr(A, B, _arrays.matrix(Q, "Q", "square"), _arrays.matrix(R, "R", "square"))
    return K, P, E

