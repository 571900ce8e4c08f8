#pragma once
// OpenMesh's OFF reader insists that the file starts with the keyword: files
// written by CGAL and others begin with comments or a blank before "OFF".
// This turns such a text into one OpenMesh accepts and checks its indices,
// which OpenMesh would otherwise trust.
#include <string>

namespace ccbn {

/// Returns the OFF text without comment lines and leading blanks.
/// \throw InputError naming `path` for a malformed header, a short file or a
///        face index out of range.
std::string normalize_off_text(const std::string& text, const std::string& path);

}  // namespace ccbn
