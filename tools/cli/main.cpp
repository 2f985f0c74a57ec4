// The `dqanim` binary: the command line of cli/app.cpp.
#include "cli/app.hpp"

int main(int argc, char** argv) { return dqanim::cli::run(argc, argv); }
