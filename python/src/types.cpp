#include "types.hpp"

namespace polycone::python {

PythonTypes& types() {
  static PythonTypes* t = new PythonTypes();  // leaked on purpose: see types.hpp
  return *t;
}

const PythonTypes& registered_types() {
  const PythonTypes& t = types();
  if (!t.rows)
    throw std::runtime_error("polycone._polycone is used through `import polycone` only");
  return t;
}

}  // namespace polycone::python
