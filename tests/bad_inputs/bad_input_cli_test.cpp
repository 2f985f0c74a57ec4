// The bad-input corpus through the built `dqanim` binary: for every case of every folder of
// tests/bad_inputs/ that has a `command` file, dqanim must exit with the expected code, print
// exactly the expected message on stderr, nothing on stdout, and change nothing in any folder the
// case touches, down to the bytes of every file (README.md there).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bad_inputs/bad_input_corpus.hpp"
#include "support/run_cli.hpp"

namespace dqanim::test {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = fs::path(DQANIM_SOURCE_DIR);
const fs::path kCorpusDir = kSourceDir / "tests" / "bad_inputs";

/// Every file and directory under `root` (relative paths), following no symbolic links.
std::set<std::string> listing(const fs::path& root) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    names.insert(entry.path().lexically_relative(root).string());
  }
  return names;
}

/// Regular files up to this size are kept byte for byte in a snapshot; larger ones (the sparse
/// giants some cases make in {gen}) by their inode, size and change times, which a write or a
/// replacement changes too, without reading gigabytes per case.
constexpr std::uintmax_t kSnapshotBytesLimit = std::uintmax_t{16} << 20;

/// What a snapshot keeps of one entry: its type, mode and inode; but for a directory (whose
/// times change when a temporary file comes and goes: its entries are compared one by one) its
/// size and modification and change times; a link's target; a small regular file's bytes.
/// FIFOs and devices are never opened.
std::string fingerprint(const fs::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return "(gone)";
  std::ostringstream out;
  out << "mode " << st.st_mode << " inode " << st.st_ino;
  if (!S_ISDIR(st.st_mode)) {
    out << " size " << st.st_size << " mtime " << st.st_mtim.tv_sec << "." << st.st_mtim.tv_nsec
        << " ctime " << st.st_ctim.tv_sec << "." << st.st_ctim.tv_nsec;
  }
  if (S_ISLNK(st.st_mode)) out << " -> " << fs::read_symlink(path).string();
  if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) <= kSnapshotBytesLimit) {
    std::ifstream in(path, std::ios::binary);
    out << " bytes " << std::string(std::istreambuf_iterator<char>(in), {});
  }
  return out.str();
}

/// Every entry under each of `roots` (not following links) with its fingerprint, by path.
using Snapshot = std::map<fs::path, std::string>;
Snapshot snapshot(const std::set<fs::path>& roots) {
  Snapshot entries;
  for (const fs::path& root : roots) {
    entries[root] = fingerprint(root);
    if (!fs::is_directory(fs::symlink_status(root))) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      entries[entry.path()] = fingerprint(entry.path());
    }
  }
  return entries;
}

/// The paths that appeared, went or changed between two snapshots, one a line.
std::string changes(const Snapshot& before, const Snapshot& after) {
  std::ostringstream out;
  for (const auto& [path, print] : before) {
    const auto now = after.find(path);
    if (now == after.end()) {
      out << "  removed: " << path.string() << "\n";
    } else if (now->second != print) {
      out << "  changed: " << path.string() << "\n";
    }
  }
  for (const auto& [path, print] : after) {
    if (!before.contains(path)) out << "  written: " << path.string() << "\n";
  }
  return out.str();
}

/// The folders a case touches: the scratch directory (its working directory and {gen}; not
/// through its `tests` link), the case's corpus folder, and the folder of every argument that
/// names an existing path below the source tree's tests/ (an input, or an output over one).
std::set<fs::path> touchedFolders(const fs::path& scratch, const fs::path& corpus_folder,
                                  const fs::path& cwd, const std::vector<std::string>& args) {
  const fs::path tests = fs::canonical(kSourceDir / "tests");
  std::set<fs::path> folders = {scratch, fs::canonical(corpus_folder)};
  for (const std::string& arg : args) {
    const fs::path named = fs::path(arg).is_absolute() ? fs::path(arg) : cwd / arg;
    std::error_code error;
    if (!fs::exists(fs::symlink_status(named, error))) continue;
    const fs::path folder = fs::weakly_canonical(named.parent_path(), error);
    const auto [t, f] = std::mismatch(tests.begin(), tests.end(), folder.begin(), folder.end());
    if (!error && t == tests.end() && f != folder.end()) folders.insert(folder);  // below tests/
  }
  return folders;
}

/// A case still running after this long is a hang: it is killed and fails.
constexpr double kCaseTimeLimitSeconds = 60;
/// A case's address-space limit: a runaway allocation fails the case instead of taking the
/// machine. dqanim's own limits are far below it; its mesh-import child has its own 4 GiB.
constexpr std::uint64_t kCaseMemoryLimitBytes = std::uint64_t{8} << 30;

/// `program` as execve() needs it: as given when it has a '/', else the first match on PATH.
fs::path findProgram(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return program;
}

std::vector<std::string> words(const std::string& line,
                               const std::function<std::string(std::string)>& substitute) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string word; in >> word;) out.push_back(substitute(word));
  return out;
}

struct CaseId {
  std::string folder, name;
};

/// "FOLDER/NAME" in gtest's messages, instead of the bytes of the two strings.
void PrintTo(const CaseId& id, std::ostream* out) { *out << id.folder << '/' << id.name; }

std::vector<CaseId> allCases() {
  std::vector<CaseId> cases;
  std::vector<std::string> folders;
  for (const auto& entry : fs::directory_iterator(kCorpusDir)) {
    if (entry.is_directory() && readBadInputCommand(entry.path())) {
      folders.push_back(entry.path().filename().string());
    }
  }
  std::sort(folders.begin(), folders.end());
  for (const std::string& folder : folders) {
    for (const std::string& name : badInputCaseNames(kCorpusDir / folder)) {
      cases.push_back({folder, name});
    }
  }
  return cases;
}

class BadInput : public ::testing::TestWithParam<CaseId> {};

TEST_P(BadInput, IsRefusedWithTheExpectedExitCodeAndMessageAndNoOutput) {
  const CaseId id = GetParam();
  const fs::path folder = kCorpusDir / id.folder;
  const BadInputCommand command = *readBadInputCommand(folder);
  const BadInputCase c = readBadInputCase(folder, id.name);

  // A scratch directory as the working directory, with `tests` linking to the source tree so
  // that inputs are named by their repository paths; whatever the command writes lands in it.
  const fs::path scratch =
      fs::temp_directory_path() /
      ("dqanim_bad_input_" + std::to_string(::getpid()) + "_" + id.folder + "_" + id.name);
  fs::remove_all(scratch);
  const fs::path cwd = scratch / "cwd", gen = scratch / "gen";
  fs::create_directories(cwd);
  fs::create_directories(gen);
  fs::create_directory_symlink(kSourceDir / "tests", cwd / "tests");

  const auto substitute = [&](std::string s) {
    if (c.input) {
      s = replaceAll(s, "{input}",
                     (fs::path("tests") / "bad_inputs" / id.folder / c.input->filename()).string());
    }
    s = replaceAll(s, "{tmp}", cwd.string());
    s = replaceAll(s, "{gen}", gen.string());
    // The folder as the command sees it (through the scratch directory's link).
    return replaceAll(s, "{dir}", (cwd / "tests" / "bad_inputs" / id.folder).string());
  };
  const std::vector<std::string> args = words(c.args.value_or(command.args), substitute);
  ASSERT_FALSE(args.empty());
  ASSERT_TRUE(c.input || c.args) << id.name << ": neither an input file nor an args line";
  if (c.setup) {
    const std::vector<std::string> setup = words(*c.setup, substitute);
    ASSERT_FALSE(setup.empty());
    const CliRun made =
        runProgram(findProgram(setup[0]), std::vector<std::string>(setup.begin() + 1, setup.end()),
                   {.cwd = cwd, .time_limit_s = kCaseTimeLimitSeconds});
    ASSERT_EQ(made.exit_code, 0) << "setup: " << made.err;
    ASSERT_EQ(listing(cwd), std::set<std::string>{"tests"}) << "setup wrote outside {gen}";
  }

  const std::set<fs::path> touched = touchedFolders(scratch, folder, cwd, args);
  const Snapshot before = snapshot(touched);
  std::vector<std::string> env;
  for (const std::string& variable : c.env) env.push_back(substitute(variable));
  const RunOptions limits{.cwd = cwd,
                          .env = env,
                          .time_limit_s = kCaseTimeLimitSeconds,
                          .memory_limit_bytes = kCaseMemoryLimitBytes};
  const CliRun run = runCli(args, limits);
  ASSERT_FALSE(run.timed_out) << id.name << ": still running after " << kCaseTimeLimitSeconds
                              << " s (a hang)";

  std::string expected_err = substitute(c.message) + "\n";
  const std::string prefix = c.prefix.value_or(command.prefix);
  if (!prefix.empty()) expected_err = prefix + " " + expected_err;
  EXPECT_EQ(run.exit_code, c.exit_code) << "stderr: " << run.err;
  EXPECT_EQ(run.err, expected_err);
  EXPECT_EQ(run.out, "") << "stdout must stay empty on refusal";
  EXPECT_EQ(changes(before, snapshot(touched)), "")
      << "a case that is refused must leave every folder it touches as it was";
  fs::remove_all(scratch);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<CaseId>& param_info) {
                           return param_info.param.folder + "_" + param_info.param.name;
                         });

TEST(BadInputCorpus, EveryInputFileHasItsExpectationAndEveryFolderIsCovered) {
  for (const auto& entry : fs::directory_iterator(kCorpusDir)) {
    if (!entry.is_directory()) continue;
    const fs::path folder = entry.path();
    std::size_t cases = 0;
    for (const auto& file : fs::directory_iterator(folder)) {
      const fs::path& p = file.path();
      if (!file.is_regular_file() || p.filename() == "command" || p.extension() == ".expected") {
        continue;
      }
      EXPECT_TRUE(fs::exists(folder / (p.stem().string() + ".expected")))
          << p << " has no .expected file";
      ++cases;
    }
    // Folders whose cases make their (large) inputs at test time hold few input files.
    EXPECT_GE(std::max(cases, badInputCaseNames(folder).size()), 8u) << folder;
    for (const std::string& name : badInputCaseNames(folder)) {
      EXPECT_NO_THROW(readBadInputCase(folder, name)) << folder / name;
    }
  }
  // Every folder runs through the binary.
  EXPECT_TRUE(readBadInputCommand(kCorpusDir / "factor"));
  EXPECT_TRUE(readBadInputCommand(kCorpusDir / "diff"));
  EXPECT_TRUE(readBadInputCommand(kCorpusDir / "scene"));
  EXPECT_TRUE(readBadInputCommand(kCorpusDir / "mesh"));
  EXPECT_TRUE(readBadInputCommand(kCorpusDir / "output"));
  EXPECT_TRUE(readBadInputCommand(kCorpusDir / "policy"));
  EXPECT_TRUE(readBadInputCommand(kCorpusDir / "motion"));
}

}  // namespace
}  // namespace dqanim::test
