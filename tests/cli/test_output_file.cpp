// apps/polycone/output_file.hpp: an output appears whole or not at all. A stop requested
// while the answer is written (Ctrl-C, SIGTERM) leaves OUT as it was and no temporary file;
// devices are written in place; a link's target is replaced, and the link kept.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "apps/polycone/output_file.hpp"
#include "polycone/core/budget.hpp"
#include "polycone/core/errors.hpp"

namespace polycone::cli {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The folder's entries but the given file: no temporary file left behind.
std::size_t others_in(const fs::path& folder, const fs::path& except) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(folder)) n += e.path() != except;
  return n;
}

struct Folder {
  fs::path path = fs::temp_directory_path() / ("polycone_output_" + std::to_string(::getpid()));
  Folder() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
};

TEST(OutputFile, AppearsOnlyAtCommit) {
  const Folder f;
  const fs::path out = f.path / "answer.ext";
  {
    OutputFile o(out.string());
    o.stream() << std::string(1 << 20, 'x');
    EXPECT_FALSE(fs::exists(out)) << "nothing at OUT before the commit";
    o.commit();
  }
  EXPECT_EQ(fs::file_size(out), std::size_t(1) << 20);
  EXPECT_EQ(others_in(f.path, out), 0U);
}

TEST(OutputFile, AStopWhileWritingKeepsTheOldFile) {
  const Folder f;
  const fs::path out = f.path / "answer.ext";
  std::ofstream(out) << "the old answer\n";
  {
    OutputFile o(out.string());
    o.stream() << std::string(1 << 20, 'y');
    request_stop(2);  // Ctrl-C arrives while the answer is written
    EXPECT_THROW(o.commit(), Interrupted);
  }
  clear_stop_request();
  EXPECT_EQ(slurp(out), "the old answer\n");
  EXPECT_EQ(others_in(f.path, out), 0U) << "the temporary file is removed";
  // a new file is not created at all
  const fs::path fresh = f.path / "fresh.ext";
  request_stop(15);
  EXPECT_THROW(write_output(fresh.string(), "text"), Interrupted);
  clear_stop_request();
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_EQ(others_in(f.path, out), 0U);
}

TEST(OutputFile, AFailureBeforeCommitLeavesNothing) {
  const Folder f;
  const fs::path out = f.path / "answer.ext";
  {
    OutputFile o(out.string());
    o.stream() << "half an answer";
  }  // an exception unwinding past the output, say
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(others_in(f.path, out), 0U);
}

TEST(OutputFile, DevicesAreWrittenInPlaceAndLinksFollowed) {
  const Folder f;
  write_output("/dev/null", "discarded");  // not renamed over: /dev/null stays a device
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  const fs::path target = f.path / "target.ine", link = f.path / "link.ine";
  std::ofstream(target) << "old";
  fs::create_symlink(target, link);
  write_output(link.string(), "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(target), "new");
  EXPECT_THROW(write_output((f.path / "no" / "such" / "folder.ine").string(), "x"), OutputError);
}

TEST(OutputFile, KeepsTheReplacedFilesPermissions) {
  const Folder f;
  const fs::path out = f.path / "run.sh";
  std::ofstream(out) << "old";
  fs::permissions(out, fs::perms::owner_all | fs::perms::group_read);
  write_output(out.string(), "new");
  EXPECT_EQ(fs::status(out).permissions(), fs::perms::owner_all | fs::perms::group_read);
}

}  // namespace
}  // namespace polycone::cli
