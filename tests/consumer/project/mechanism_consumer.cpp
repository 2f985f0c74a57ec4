// The mechanism component from outside dqanim: the JSON report of a motion polynomial file with
// its exact factorizations, as `dqanim factor --exact FILE` prints it.
#include <fstream>
#include <iostream>
#include <sstream>

#include "dqanim/mechanism/factor_report.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  std::ifstream file(argv[1]);
  std::stringstream text;
  text << file.rdbuf();
  const auto input = dqanim::mechanism::parseFactorInput(text.str(), argv[1]);
  if (!input) return std::cerr << input.error().message << "\n", 2;
  const auto outcome = dqanim::mechanism::factorMotionPolynomial(*input, {.exact = true});
  if (!outcome.report) return std::cerr << outcome.report.error().message << "\n", 1;
  std::cout << dqanim::mechanism::formatFactorJson(*outcome.report);
}
