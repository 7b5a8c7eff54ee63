// Private: a PCD header checked by gopla before PCL reads the file. PCL 1.13
// allocates what the header declares (a 1 KB file claiming 10^8 points took
// 2 GB) and prints a line per point of a field with an unknown TYPE.
#pragma once

#include <string>

namespace gopla::geometry::detail {

// Throws InputError "FILE:LINE: ..." unless the header is one PCL reads
// sensibly: FIELDS/SIZE/TYPE/COUNT agree, TYPE is F, I or U with a size PCL
// knows, WIDTH x HEIGHT = POINTS within limits::kCloudPoints, and the file
// holds at least the data the header declares.
void check_pcd_header(const std::string& file);

}  // namespace gopla::geometry::detail
