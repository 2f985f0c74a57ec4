#pragma once
/// \file
/// assimp lives in a module of its own, `dqanim_assimp_import.so`, loaded with dlopen() by the first
/// mesh file imported in a process, so that a process that imports none — `dqanim diff`, `factor`,
/// `poses`, a render of built-in primitives — does not map and relocate libassimp and its
/// libraries (libdraco, libminizip): 18 ms of every start on the development machine, a quarter
/// of `dqanim diff`'s whole time on a 1080p pair (docs/performance.md, "Start-up").
///
/// The module is built with the program (same compiler, same C++ library), so its entry point
/// passes C++ objects: DQANIM_ASSIMP_MODULE_ENTRY(path, &result) fills `result` as
/// importWithAssimp() documents. The name carries a version, so a stale module from another build
/// is refused instead of called with another layout.

/// The entry point's symbol.
#define DQANIM_ASSIMP_MODULE_ENTRY dqanim_assimp_import_mesh_v1
