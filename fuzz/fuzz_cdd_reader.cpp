// Fuzz target: the cdd reader (.ine/.ext, io/cdd_format). Any bytes either parse or throw
// ParseError, never crash. A file that parses is written and read back to the same matrix;
// a small one is converted with both methods, which must print the same answer, and the
// verified float path must return that same answer (certified or not).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_common.hpp"
#include "polycone/core/errors.hpp"
#include "polycone/io/cdd_cone.hpp"
#include "polycone/io/cdd_file.hpp"

using namespace polycone;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  io::CddMatrix m;
  try {
    m = io::read_cdd(in, "fuzz.ine");
  } catch (const ParseError& e) {
    fuzz::check(std::string(e.what()).rfind("fuzz.ine", 0) == 0, "message names the file",
                e.what());
    return 0;
  }
  // the format's round trip: what we write, we read back unchanged
  const std::string written = io::to_cdd_string(m);
  std::istringstream back(written);
  const io::CddMatrix again = io::read_cdd(back, "written.ine");
  fuzz::check(again.representation == m.representation && again.cols == m.cols &&
                  again.rows == m.rows && again.linearity == m.linearity,
              "write then read gives the same matrix", written);

  if (m.cols < 2 || m.cols > 7 || m.rows.size() > 12 || !fuzz::small_numbers(m.rows, 64)) {
    return 0;
  }
  ConversionOptions options;
  options.max_rays = 5000;
  try {
    options.method = ConversionMethod::double_description;
    const std::string dd = io::to_cdd_string(convert(m, options));
    options.method = ConversionMethod::reverse_search;
    const std::string rs = io::to_cdd_string(convert(m, options));
    fuzz::check(dd == rs, "the double description and reverse search agree", dd + "\n" + rs);
    options.method = ConversionMethod::automatic;
    const std::string automatic = io::to_cdd_string(convert(m, options));
    fuzz::check(dd == automatic, "the automatic method agrees", dd + "\n" + automatic);
    FloatVerification report;
    const std::string verified =
        io::to_cdd_string(io::convert_float_verified(m, FloatOptions{}, options, &report));
    // the number type may differ (real when every number fits a double): compare the rows
    std::istringstream a(dd), b(verified);
    const io::CddMatrix ma = io::read_cdd(a, "dd"), mb = io::read_cdd(b, "float");
    fuzz::check(ma.rows == mb.rows && ma.linearity == mb.linearity,
                "--float returns the exact answer, certified or not", dd + "\n" + verified);
  } catch (const InputError&) {
    // e.g. a V-representation with no point: refused with a message, as the CLI does
  } catch (const LimitError&) {
  }
  return 0;
}
