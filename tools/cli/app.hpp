#pragma once
/// \file
/// The whole `dqanim` command line as one function, so that the binary, the tests and the fuzzers
/// run the same code.

namespace dqanim::cli {

/// Parses `argv` (argv[0] is the program name), runs the subcommand and returns the exit code
/// (commands.hpp: 0 success, 1 failure while running, 2 unusable input, 3 not generic). Standard
/// output and error go through cli/standard_streams.hpp: a failed write to standard output makes
/// exit code 0 a 1, with "dqanim: cannot write to standard output: REASON" on stderr; lines on
/// stderr are cut at kMaxMessageLineBytes. A caller that gave std::cout or std::cerr buffers of
/// its own (a test capturing the output in process) keeps them: the command then writes to those
/// buffers, and a failed write to std::cout makes exit code 0 a 1 without a message.
int run(int argc, char** argv);

}  // namespace dqanim::cli
