#pragma once
// The exact rational form of a design document (DesignInput::exact): its poses as Study numbers
// in ℚ, its parameters and its free parameter, each number as written ("p/q", integers and
// decimals exactly: 0.1 is 1/10). The document has passed scene::parseDesignInput() already, so
// only exactness is judged here; which pose forms are exact is in exact_design.hpp. Private to the
// mechanism library (parseDesignInput() reads it).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "dqanim/kinematics/exact/exact_design.hpp"

namespace dqanim::mechanism {

/// The exact input, or the reason there is none ("/poses/1/rotation: a turn of 30° has no
/// rational quaternion …").
struct ExactDesignRead {
  std::optional<ExactDesignInput> input;
  std::string reason;
};

/// Reads the exact input of a parsed design document (an object with "poses", optional
/// "parameters" and "free_parameter").
ExactDesignRead readExactDesignInput(const nlohmann::ordered_json& document);

}  // namespace dqanim::mechanism
