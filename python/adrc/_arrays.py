"""Argument normalization: array-likes in, float64 arrays of the shapes the
C++ layer expects out, with clear TypeError / ValueError messages.

The rules follow python-control: a scalar is a 1x1 matrix; a 1-D array is a
column where a column is meant (B with one input, L with one output), a row
where a row is meant (C with one output), and a 1x1 matrix if it has one
element and a square matrix is meant.
"""

import numbers

import numpy as np


def _real_array(x, name):
    if x is None:
        raise TypeError(f"{name} is required (got None)")
    if isinstance(x, (str, bytes)):
        raise TypeError(f"{name} must be a real number or array, got {type(x).__name__}")
    try:
        a = np.asarray(x)
    except Exception as exc:  # ragged lists and the like
        raise ValueError(f"{name} must be a rectangular array: {exc}") from None
    if a.dtype.kind == "c":
        raise TypeError(f"{name} must be real, got a complex array")
    if a.dtype.kind == "O":
        try:
            a = a.astype(np.float64)
        except (TypeError, ValueError):
            raise TypeError(f"{name} must be a real number or array, got dtype object") from None
    elif a.dtype.kind not in "biuf":
        raise TypeError(f"{name} must be a real number or array, got dtype {a.dtype}")
    return np.ascontiguousarray(a, dtype=np.float64)


def matrix(x, name, one_d="column"):
    """A 2-D float64 array from x.

    one_d: how a 1-D array is read: "column" (n,) -> (n, 1), "row" -> (1, n),
    or "square" (only length 1 -> (1, 1); longer 1-D arrays are rejected).
    """
    a = _real_array(x, name)
    if a.ndim == 0:
        return a.reshape(1, 1)
    if a.ndim == 1:
        if one_d == "column":
            return a.reshape(-1, 1)
        if one_d == "row":
            return a.reshape(1, -1)
        if a.size == 1:
            return a.reshape(1, 1)
        raise ValueError(
            f"{name} must be a square 2-D array, got a 1-D array of length {a.size} "
            f"(use np.diag({name}) for a diagonal matrix)")
    if a.ndim == 2:
        if one_d == "square" and a.shape[0] != a.shape[1]:
            raise ValueError(f"{name} must be square, got shape {a.shape}")
        return a
    raise ValueError(f"{name} must be at most 2-D, got {a.ndim}-D with shape {a.shape}")


def vector(x, name, size=None):
    """A 1-D float64 array; a scalar is a 1-vector; a (k, 1) or (1, k) array is flattened."""
    a = _real_array(x, name)
    if a.ndim == 0:
        a = a.reshape(1)
    elif a.ndim == 2 and 1 in a.shape:
        a = a.reshape(-1)
    elif a.ndim != 1:
        raise ValueError(f"{name} must be 1-D, got shape {a.shape}")
    if size is not None and a.size != size:
        raise ValueError(f"{name} must have {size} entries, got {a.size}")
    return a


def complex_vector(x, name):
    """A 1-D complex128 array (poles)."""
    if isinstance(x, (str, bytes)):
        raise TypeError(f"{name} must be numbers, got {type(x).__name__}")
    a = np.asarray(x)
    if a.dtype.kind not in "biufc":
        try:
            a = a.astype(np.complex128)
        except (TypeError, ValueError):
            raise TypeError(f"{name} must be numbers, got dtype {a.dtype}") from None
    a = np.atleast_1d(a).astype(np.complex128)
    if a.ndim != 1:
        raise ValueError(f"{name} must be 1-D, got shape {a.shape}")
    return a


def real_scalar(x, name):
    if isinstance(x, bool) or not isinstance(x, (numbers.Real, np.floating, np.integer)):
        a = np.asarray(x) if not isinstance(x, (str, bytes)) else None
        if a is None or a.shape != () or a.dtype.kind not in "iuf":
            raise TypeError(f"{name} must be a real number, got {type(x).__name__}")
        x = a.item()
    return float(x)


def ab(A, B):
    """(A, B) of x' = A x + B u: A square, a 1-D B one column."""
    return matrix(A, "A", "square"), matrix(B, "B", "column")


def split_sys(name, args, count):
    """python-control's fn(sys, ...) form: a first argument with .A and .B."""
    if len(args) == count - 1 and hasattr(args[0], "A") and hasattr(args[0], "B"):
        return (args[0].A, args[0].B) + tuple(args[1:])
    if len(args) != count:
        raise TypeError(f"{name}() takes {count} arguments (A, B, ...), or a system and "
                        f"{count - 2} more; got {len(args)}")
    return args
