#pragma once
// Exit codes of the polycone CLI (CONVENTIONS.md 4). Fixed: scripts depend on them.
namespace polycone::cli {

inline constexpr int kExitOk = 0;
/// A yes/no test answered "no", for commands that are such tests.
inline constexpr int kExitNo = 1;
/// Bad input: a malformed or unreadable file, a usage error, an output file that cannot be
/// written. The message names the file and, where it applies, the line.
inline constexpr int kExitBadInput = 2;
/// A numerical or resource limit was reached (--max-rays, out of memory) on valid input.
inline constexpr int kExitLimit = 3;
/// A bug in polycone: an exception the library does not document. Not in CONVENTIONS.md,
/// which leaves codes above 3 free; kept distinct so that tests and users can tell a bug
/// from bad input.
inline constexpr int kExitInternal = 4;

}  // namespace polycone::cli
