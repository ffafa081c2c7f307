#pragma once
// Numbers and vectors between Python and polycone: Python ints <-> GMP integers of any size,
// Fractions <-> GMP rationals, and the inputs the module accepts (lists, tuples and numpy
// arrays of ints, floats, Fractions, Decimals and strings), each read exactly unless the
// caller asks for `rationalize`.
//
// Every function here needs the GIL. A fault in the input throws InputError naming its
// position ("rows[2][1]: nan is not a finite number"), which the module turns into
// polycone.InputError.
#include <pybind11/pybind11.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "polycone/numeric/integer.hpp"

namespace polycone::python {

namespace py = pybind11;

/// What a binary float (a Python float or a numpy floating scalar) stands for. Ints,
/// Fractions, Decimals and strings are always exact; `rationalize` changes floats only.
struct NumberPolicy {
  enum class Kind {
    exact,            ///< the double's exact value (0.1 -> 3602879701896397/2^55)
    max_denominator,  ///< the closest fraction with denominator <= max_denominator
    decimal,          ///< the shortest decimal that reads back as the same float (0.1 -> 1/10)
  };
  Kind kind = Kind::exact;
  Integer max_denominator;
  /// `tolerance=` (relative, 0 = off; used with Kind::exact only): the floats of one vector
  /// that lie within tolerance * (the vector's largest magnitude) of one another, chained,
  /// are one value, the shortest decimal of the group's middle member (settle_floats); a
  /// float read alone is its shortest decimal. Exact entries are never changed.
  double tolerance = 0;

  /// From the `rationalize=` argument: None, a positive int, or "decimal".
  /// @throws InputError for anything else.
  static NumberPolicy from(py::handle rationalize);
  /// From `rationalize=` and `tolerance=` (None, or a number from 0 to 0.01); rationalize,
  /// when given, decides and the tolerance is not used.
  static NumberPolicy from(py::handle rationalize, py::handle tolerance);
};

/// The `tolerance=` argument: None -> 0, else a number from 0 to 0.01.
/// @throws InputError for anything else (a bool, a string, a negative number, ...).
double tolerance_of(py::handle tolerance);

/// An entry of a scope read with a tolerance: its value, and when it came from a binary float
/// (`pending`), the float (`single`: a float32, whose own shortest decimal is used).
struct FloatCell {
  Rational value;
  double x = 0;
  bool pending = false;
  bool single = false;
};

/// The floats of one scope settled with a relative tolerance (> 0): those within tolerance *
/// (the scope's largest magnitude, exact entries included) of one another, chained, become
/// one value, the shortest decimal of the group's middle member; exact entries are kept.
void settle_floats(const std::vector<FloatCell*>& scope, double tolerance);

/// The position of a number in an argument, built only when a message needs it: the name,
/// then up to two indices ("rows", 2, 1 -> "rows[2][1]").
struct Where {
  std::string name;
  long i = -1;
  long j = -1;
  Where at(std::size_t index) const;
  std::string str() const;
};

/// The closest fraction to x with denominator at most max_den (>= 1); of two equally close,
/// the one with the smaller denominator (Python's Fraction.limit_denominator agrees).
Rational limit_denominator(const Rational& x, const Integer& max_den);

/// One number. @throws InputError (a bool, NaN, inf, a non-number, a malformed string).
Rational to_rational(py::handle obj, const NumberPolicy& policy, const Where& where);
/// A Python int (or an object with __index__) as an Integer; for the scene writer and the
/// sizes. @throws InputError if it is not an integer.
Integer to_integer(py::handle obj, const Where& where);

/// A vector: a sequence of numbers or a 1-D numpy array. When dim is set, the length must
/// match. @throws InputError naming the position.
std::vector<Rational> to_rational_vector(py::handle obj, const NumberPolicy& policy,
                                         const Where& where,
                                         std::optional<std::size_t> dim = std::nullopt);

/// A list of vectors (a sequence of sequences, or a 2-D numpy array), each row scaled by the
/// least common multiple of its denominators into integers (a positive factor, which
/// changes neither a face nor a span vector). `dim` is the length every row must have; when
/// unset it is taken from the first row, or the array's second dimension, and set.
/// @throws InputError naming the row (or entry) at fault.
Matrix to_integer_matrix(py::handle obj, const NumberPolicy& policy, const std::string& name,
                         std::optional<std::size_t>& dim);

/// A 3-D numpy array of integers in native byte order (k sets of m rows of n numbers), held
/// open so that its sets can be read without the GIL, in any thread (batches).
class IntegerStack {
 public:
  IntegerStack();
  ~IntegerStack();  // needs the GIL (it releases the buffer)
  IntegerStack(const IntegerStack&) = delete;
  IntegerStack& operator=(const IntegerStack&) = delete;
  /// Opens obj; false (and nothing held) when it is not such an array. Needs the GIL.
  bool open(py::handle obj);
  std::size_t sets() const;
  std::size_t rows() const;
  std::size_t cols() const;
  /// Set k as integer rows. Touches no Python object: safe without the GIL.
  Matrix at(std::size_t k) const;

 private:
  struct View;
  std::unique_ptr<View> view_;
};

/// The lcm L of the denominators and L * v, an integer vector.
Vector scale_to_integers(const std::vector<Rational>& v, Integer* factor = nullptr);

// ---- out ----
py::object to_python(const Integer& x);
/// A Fraction (even when the denominator is 1). Results use to_python_number instead: one
/// exact type throughout the module, as in the reports (docs/PYTHON.md).
py::object to_fraction(const Rational& x);
/// An int when the denominator is 1, else a Fraction.
py::object to_python_number(const Rational& x);
py::list to_python(const Vector& v);
/// Each an int when integral, else a Fraction (to_python_number).
py::list to_python(const std::vector<Rational>& v);
py::list to_python(const std::vector<std::size_t>& v);
/// A polycone.Rows (a list of integer vectors that knows its dimension and has as_array()).
py::object to_rows(const Matrix& m, std::size_t dim);

/// " (called with 2 positional arguments and the keywords dim=)", for a TypeError's message;
/// "" when there were none.
std::string called_with(const py::args& args, const py::kwargs& kwargs);

/// Is obj a numpy array? (false when numpy was never imported: nothing can be one then).
bool is_numpy_array(py::handle obj);

}  // namespace polycone::python
