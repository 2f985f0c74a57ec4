#pragma once
/// \file
/// dqanim's version ("0.1.0"): what `dqanim --version` prints and what a render manifest records
/// (preview/render_manifest.hpp), so that frames of another version are not taken for this one's.
///
///   std::printf("dqanim %s\n", dqanim::version());

namespace dqanim {

/// The project version of the build, major.minor.patch.
const char* version();

}  // namespace dqanim
