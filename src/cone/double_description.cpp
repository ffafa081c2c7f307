// Explicit instantiations of the double description method, one per arithmetic, so the
// template is compiled once.
#include "double_description.hpp"

namespace polycone::detail {

template class DoubleDescription<std::int64_t>;
template class DoubleDescription<Int128>;
template class DoubleDescription<mpz_class>;
template class DoubleDescription<double>;

}  // namespace polycone::detail
