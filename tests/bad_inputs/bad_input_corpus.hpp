#pragma once
/// \file
/// Reading the bad-input corpus tests/bad_inputs/<folder>/ (format in tests/bad_inputs/README.md).
///
/// A case NAME is the file NAME.expected plus, usually, one input file NAME.<ext> next to it:
///   [setup ARG...]  optional: a program run first (in the scratch directory), to make inputs
///                   that cannot be committed (FIFOs, symbolic link loops, large files) in {gen}
///   [args ARG...]   optional: the command line after `dqanim` (overrides the folder's command)
///   [env NAME=VALUE] optional, repeatable: a variable set for the command (DQANIM_POLICY=…)
///   [prefix TEXT]   optional: overrides the folder's prefix (`prefix` alone: none)
///   exit N          the expected exit code
///   MESSAGE...      every remaining line: exactly what goes to stderr (the folder's prefix and a
///                   space are put in front of the first line)
/// `{input}` in arguments stands for the input file's path relative to the repository root
/// (tests/bad_inputs/<folder>/NAME.<ext>), `{tmp}` for the scratch directory the command runs in
/// `{dir}` for the absolute path of the folder as the code under test sees it, and `{gen}` for a
/// fresh directory outside the scratch directory where `setup` makes its files; `{dir}`, `{tmp}`
/// and `{gen}` are also replaced in messages. The optional file `command` of a folder holds the default `args …` line and a
/// `prefix …` line.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dqanim::test {

/// One case of the corpus.
struct BadInputCase {
  std::string name;
  /// The input file NAME.<ext>, if there is one.
  std::optional<std::filesystem::path> input;
  /// The `setup` line without the keyword, if given.
  std::optional<std::string> setup;
  /// The `args` line without the keyword, if given.
  std::optional<std::string> args;
  /// The `env` lines without the keyword ("NAME=VALUE"), in order.
  std::vector<std::string> env;
  /// The `prefix` line without the keyword, if given.
  std::optional<std::string> prefix;
  int exit_code = -1;
  /// The message lines, joined with '\n', without a trailing newline.
  std::string message;
};

/// A folder's `command` file: the default arguments and the message prefix.
struct BadInputCommand {
  std::string args;
  std::string prefix;
};

inline std::string readTextFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Replaces every occurrence of `from` in `text` by `to`.
inline std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) {
    text.replace(at, from.size(), to);
  }
  return text;
}

/// The names of the cases in `folder` (stems of the *.expected files), sorted.
inline std::vector<std::string> badInputCaseNames(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".expected") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// Reads case `name` of `folder`; throws std::runtime_error on a malformed .expected file or when
/// more than one input file carries the name.
inline BadInputCase readBadInputCase(const std::filesystem::path& folder, const std::string& name) {
  BadInputCase c;
  c.name = name;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const auto& p = entry.path();
    if (!entry.is_regular_file() || p.stem() != name || p.extension() == ".expected") continue;
    if (c.input) throw std::runtime_error(name + ": more than one input file");
    c.input = p;
  }
  std::istringstream lines(readTextFile(folder / (name + ".expected")));
  std::string line;
  std::vector<std::string> message;
  bool have_exit = false;
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!have_exit && line.rfind("setup ", 0) == 0 && !c.setup) {
      c.setup = line.substr(6);
    } else if (!have_exit && line.rfind("args ", 0) == 0 && !c.args) {
      c.args = line.substr(5);
    } else if (!have_exit && line.rfind("env ", 0) == 0) {
      c.env.push_back(line.substr(4));
    } else if (!have_exit && (line == "prefix" || line.rfind("prefix ", 0) == 0)) {
      c.prefix = line.size() > 7 ? line.substr(7) : std::string();
    } else if (!have_exit && line.rfind("exit ", 0) == 0) {
      c.exit_code = std::stoi(line.substr(5));
      have_exit = true;
    } else if (have_exit) {
      message.push_back(line);
    } else {
      throw std::runtime_error(
          name +
          ".expected: expected \"setup\", \"args\", \"env\", \"prefix\" or \"exit N\", got \"" +
          line + "\"");
    }
  }
  if (!have_exit) throw std::runtime_error(name + ".expected: no \"exit N\" line");
  while (!message.empty() && message.back().empty()) message.pop_back();
  if (message.empty()) throw std::runtime_error(name + ".expected: no message");
  for (std::size_t i = 0; i < message.size(); ++i) {
    c.message += (i ? "\n" : "") + message[i];
  }
  return c;
}

/// Reads `folder/command` if it exists.
inline std::optional<BadInputCommand> readBadInputCommand(const std::filesystem::path& folder) {
  const std::filesystem::path path = folder / "command";
  if (!std::filesystem::exists(path)) return std::nullopt;
  BadInputCommand command;
  std::istringstream lines(readTextFile(path));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("args ", 0) == 0) command.args = line.substr(5);
    if (line.rfind("prefix ", 0) == 0) command.prefix = line.substr(7);
  }
  return command;
}

}  // namespace dqanim::test
