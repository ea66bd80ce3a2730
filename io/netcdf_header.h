// A bounds check of netCDF classic headers (CDF-1, CDF-2 64-bit offset, CDF-5), run before the
// netCDF library opens a file: corrupt headers can make nc_open run for minutes, and a truncated
// file reads back as fill values without an error. Format: "The NetCDF Classic Format
// Specification" (Unidata NetCDF Users Guide, "File Format Specifications").
#pragma once
#include <string>

namespace geode::io {

// True when the classic-format header of the file at `path` parses with every count and name
// inside the file, and every variable's data lies inside the file. `error` says what is wrong.
// HDF5-based (netCDF-4) files are not checked and pass.
bool check_netcdf_classic(const std::string& path, std::string& error);

}  // namespace geode::io
