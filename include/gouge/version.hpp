#pragma once
// gouge's version.
namespace gouge {
/// Major, minor and patch version of the library.
inline constexpr int version_major = 0, version_minor = 1, version_patch = 0;
/// The version as text.
inline constexpr const char* version_string = "0.1.0";
}  // namespace gouge
