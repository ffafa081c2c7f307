"""Numbers in and out: Python ints of any size, Fractions, floats read exactly or rationalized,
Decimals, strings, numpy arrays of every integer and float dtype; and the faults, each
named by its position."""
import random
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import polycone
from polycone import Cone, InputError


def ray_of(x):
    """The one ray of span{x} in R^len(x), as polycone returns it (primitive)."""
    return Cone.from_span([x]).rays[0]


def test_small_and_huge_ints_round_trip():
    for v in ([3, -5, 7], [2**63 - 1, 1, 0], [-(2**63), 1, 0], [2**64 + 1, 3, 0], [10**400 + 1, 7, -1]):
        assert ray_of(v) == v
    # past Python's 4300-digit limit on int <-> str: the module converts through base 16
    big = 10**5000 + 1
    r = ray_of([big, 3])
    assert r == [big, 3] and type(r[0]) is int


def test_outputs_are_python_ints():
    c = Cone.from_face(np.array([[0, 1, 1], [-1, 1, -2], [0, -1, 0], [0, -1, -2]], dtype=np.int16))
    for rows in (c.rays, c.lines, c.faces, c.equalities):
        assert isinstance(rows, polycone.Rows) and isinstance(rows, list)
        for v in rows:
            assert all(type(x) is int for x in v)
    assert c.rays == [[1, 0, 0]]


@pytest.mark.parametrize(
    "dtype",
    [np.int8, np.int16, np.int32, np.int64, np.uint8, np.uint16, np.uint32, np.uint64, np.intp, np.longlong],
)
def test_numpy_integer_dtypes(dtype):
    rows = np.array([[1, 0, 0], [0, 2, 0], [0, 0, 3]], dtype=dtype)
    c = Cone.from_span(rows)
    assert c.faces == [[-1, 0, 0], [0, -1, 0], [0, 0, -1]]
    # a strided, non-contiguous view and a Fortran-ordered copy read the same
    big = np.zeros((6, 6), dtype=dtype)
    big[::2, ::2] = rows
    assert Cone.from_span(big[::2, ::2]).faces == c.faces
    assert Cone.from_span(np.asfortranarray(rows)).faces == c.faces
    # scalars of the dtype, in lists
    assert ray_of([dtype(3), dtype(5)]) == [3, 5]


def test_numpy_uint64_past_int64():
    x = np.array([[2**64 - 1, 1]], dtype=np.uint64)
    assert Cone.from_span(x).rays == [[2**64 - 1, 1]]


@pytest.mark.parametrize("dtype", [np.float16, np.float32, np.float64, np.longdouble])
def test_numpy_float_dtypes_exact(dtype):
    values = np.array([0.1, -2.5, 3.0], dtype=dtype)
    exact = [Fraction(float(v)) if dtype != np.longdouble else Fraction(*v.as_integer_ratio()) for v in values]
    got = Cone.from_span(values[None, :]).rays[0]
    assert got == primitive_of(exact)
    # byte-swapped arrays go through the element path and agree
    swapped = values.astype(values.dtype.newbyteorder(">"))
    assert Cone.from_span(swapped[None, :]).rays[0] == got


def primitive_of(fractions):
    from math import gcd, lcm

    den = 1
    for f in fractions:
        den = lcm(den, f.denominator)
    ints = [int(f * den) for f in fractions]
    g = 0
    for i in ints:
        g = gcd(g, abs(i))
    return [i // g for i in ints]


def test_floats_are_read_exactly():
    # 0.1 is 3602879701896397 / 2^55, so the ray [0.1, 1] is [3602879701896397, 2^55]
    assert ray_of([0.1, 1]) == [3602879701896397, 2**55]
    f = Fraction(1e-300)
    assert ray_of([1e-300, 1]) == [f.numerator, f.denominator]


def test_rationalize_decimal_and_max_denominator():
    assert Cone.from_span([[0.1, 1]], rationalize="decimal").rays == [[1, 10]]
    assert Cone.from_span([[np.float32(0.1), 1]], rationalize="decimal").rays == [[1, 10]]
    assert Cone.from_span([[1 / 3, 1]], rationalize=1000).rays == [[1, 3]]
    # ints, Fractions and strings are never rationalized
    assert Cone.from_span([[Fraction(1, 3000), "1/7000", 1]], rationalize=10).rays == [[7, 3, 21000]]


def test_rationalize_agrees_with_limit_denominator():
    rng = random.Random(14)
    for _ in range(2000):
        x = rng.uniform(-10, 10) * 10 ** rng.randint(-6, 3)
        n = rng.choice([1, 2, 3, 7, 10, 100, 999, 10**6, 2**40])
        want = Fraction(x).limit_denominator(n)
        got = Cone.from_span([[x, 1]], rationalize=n).rays[0]
        # the ray [x', 1] with x' = p/q is [p, q] (or [-p, q]) up to the primitive scaling
        assert Fraction(got[0], got[1]) == want, (x, n)


def test_fractions_decimals_strings():
    assert ray_of([Fraction(1, 2), Fraction(-1, 3), 1]) == [3, -2, 6]
    assert ray_of([Decimal("0.1"), Decimal("2.5e-3"), 1]) == [40, 1, 400]
    assert ray_of(["3/2", "0.1", "1e-3", "-7"]) == primitive_of([Fraction(3, 2), Fraction(1, 10), Fraction(1, 1000), Fraction(-7)])
    # huge exponents within the parser's limits are exact
    assert ray_of(["1e400", 1]) == [10**400, 1]


def test_containment_certificate_scaled_back():
    # the vector is given with fractions: the coefficients refer to it, not to a scaled copy
    c = Cone.from_span([[1, 0], [0, 1]])
    r = c.contains([Fraction(1, 2), Fraction(1, 3)], method="lp")
    assert r.contains
    rebuilt = [sum(k * g[i] for k, g in zip(r.ray_coefficients, r.rays)) for i in range(2)]
    assert rebuilt == [Fraction(1, 2), Fraction(1, 3)]


@pytest.mark.parametrize(
    "rows, where, what",
    [
        ([[1, 0], [0, float("nan")]], "rows[1][1]", "nan is not a finite number"),
        ([[1, float("inf")]], "rows[0][1]", "inf is not a finite number"),
        ([[1, True]], "rows[0][1]", "bool"),
        ([[1, None]], "rows[0][1]", "None"),
        ([[1, "abc"]], "rows[0][1]", "abc"),
        ([[1, "1/0"]], "rows[0][1]", ""),
        ([[1, 2j]], "rows[0][1]", "complex"),
        ([[1, [2]]], "rows[0][1]", "sequence"),
        ([[1, 0], [1, 0, 0]], "rows[1]", "expected 2 numbers, got 3"),
        ([1, 0], "rows[0]", "list of one vector"),
        ("10", "rows", "expected a list of vectors"),
        ({1: 2}, "rows", "expected a list of vectors"),
        ([[1, 0], {0, 1}], "rows[1]", "expected a vector"),
        ([[1, Decimal("NaN")]], "rows[0][1]", "not a finite number"),
        ([[1, "1e999999999"]], "rows[0][1]", "exponent"),
    ],
)
def test_bad_numbers_name_their_position(rows, where, what):
    with pytest.raises(InputError) as e:
        Cone.from_face(rows)
    assert str(e.value).startswith(where + ":"), str(e.value)
    assert what in str(e.value)
    assert isinstance(e.value, ValueError)


def test_bad_numpy_arrays():
    with pytest.raises(InputError, match=r"rows\[1\]\[0\]: nan"):
        Cone.from_face(np.array([[1.0, 0.0], [np.nan, 1.0]]))
    with pytest.raises(InputError, match="boolean array"):
        Cone.from_face(np.array([[True, False]]))
    with pytest.raises(InputError, match="complex array"):
        Cone.from_face(np.array([[1 + 0j, 0]]))
    with pytest.raises(InputError, match=r"a 2-D array\), got an array of shape \(3,\)"):
        Cone.from_face(np.array([1, 0, 0]))
    with pytest.raises(InputError, match=r"vectors of 2 numbers, got an array of shape \(1, 3\)"):
        Cone.from_face([[1, 0]], np.array([[1, 0, 0]]))
    with pytest.raises(InputError, match=r"rows\[0\]\[1\]: expected a number, got a bool"):
        Cone.from_face([[1, np.bool_(True)]])
    with pytest.raises(InputError, match=r"rows\[0\]\[0\]: inf"):
        Cone.from_face(np.array([[np.inf, 1]], dtype=np.float32))
    with pytest.raises(InputError, match="dates or times"):
        Cone.from_face(np.array([["2024-01-01", "2024-01-02"]], dtype="datetime64[D]"))
    # an array of strings is read entry by entry, exactly
    assert Cone.from_span(np.array([["1/2", "0.25"]])).rays == [[2, 1]]


def test_object_arrays_and_mixed():
    a = np.array([[Fraction(1, 2), 1], [2**70, "3"]], dtype=object)
    assert Cone.from_span(a).rays == sorted([[1, 2], [2**70, 3]])


def test_empty_and_degenerate_inputs():
    with pytest.raises(InputError, match="give dim="):
        Cone.from_face([])
    whole = Cone.from_face([], dim=3)
    assert whole.faces == [] and whole.rays == [] and sorted(whole.lines) == sorted([[1, 0, 0], [0, 1, 0], [0, 0, 1]])
    zero = Cone.from_span(np.zeros((0, 4), dtype=np.int64))
    assert zero.dim == 4 and zero.rays == [] and zero.lines == [] and len(zero.equalities) == 4
    assert zero.rays.dim == 4 and zero.rays.as_array().shape == (0, 4)
    # a zero row is no constraint, a zero ray no generator
    assert Cone.from_face([[0, 0]]).lines == Cone.whole_space(2).lines
    assert Cone.from_span([[0, 0, 0]]).rays == []
    # R^0
    r0 = Cone.from_span([], dim=0)
    assert r0.dim == 0 and r0.rays == []


def test_rationalize_argument_checked():
    for bad in (0, -3, "fraction", 1.5, True):
        with pytest.raises(InputError, match="rationalize"):
            Cone.from_span([[1.5, 1]], rationalize=bad)


def test_as_array_views():
    c = Cone.from_span([[1, 2, 3], [2**80, 0, 1]])
    arr = c.rays.as_array()
    assert arr.dtype == np.float64 and arr.shape == (2, 3)
    assert arr[1, 0] == float(2**80)
    exact = c.rays.as_array(dtype=object)
    assert exact[1, 0] == 2**80 and type(exact[1, 0]) is int
    assert polycone.as_array([Fraction(1, 3), 1]).tolist() == [1 / 3, 1.0]
