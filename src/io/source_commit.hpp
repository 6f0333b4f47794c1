#pragma once

namespace tribosph::io {

/// The git commit of the sources this binary was built from: 12 hex digits, with "-dirty" when
/// tracked files differed from it, or "unknown" when it was built outside a git checkout. Written
/// at build time (cmake/source_commit.cmake); run.log, summary.json (`tribosph_commit`) and
/// every checkpoint record it, so that each number can be traced to the code that made it.
const char* source_commit();

}  // namespace tribosph::io
