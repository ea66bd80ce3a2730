#include "io/netcdf_header.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

namespace geode::io {

namespace {

struct Header {
  std::string buf;  // the first bytes of the file
  std::uint64_t file_size = 0;
  std::size_t pos = 0;
  int version = 1;             // 1, 2 or 5
  bool short_of_data = false;  // ran past buf (may need a longer read)

  bool take(std::size_t n) {
    if (n > buf.size() - pos) {
      short_of_data = true;
      return false;
    }
    pos += n;
    return true;
  }
  bool be(int bytes, std::uint64_t& v) {
    if (static_cast<std::size_t>(bytes) > buf.size() - pos) {
      short_of_data = true;
      return false;
    }
    v = 0;
    for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(buf[pos + i]);
    pos += static_cast<std::size_t>(bytes);
    return true;
  }
  bool count(std::uint64_t& v) { return be(version == 5 ? 8 : 4, v); }
  bool name() {
    std::uint64_t n;
    if (!count(n) || n > file_size) return false;
    return take(static_cast<std::size_t>((n + 3) / 4 * 4));
  }
};

int type_size(std::uint64_t t) {
  switch (t) {
    case 1:
    case 2:
    case 7:
      return 1;  // byte, char, ubyte
    case 3:
    case 8:
      return 2;  // short, ushort
    case 4:
    case 5:
    case 9:
      return 4;  // int, float, uint
    case 6:
    case 10:
    case 11:
      return 8;  // double, int64, uint64
  }
  return 0;
}

// ABSENT (two zero words) or a tagged list of nelems entries.
bool list_header(Header& h, std::uint64_t tag, std::uint64_t& n) {
  std::uint64_t t;
  if (!h.be(4, t) || !h.count(n)) return false;
  if (t == 0 && n == 0) return true;
  return t == tag && n <= h.file_size;
}

bool attributes(Header& h) {
  std::uint64_t n;
  if (!list_header(h, 0x0C, n)) return false;
  for (std::uint64_t i = 0; i < n; ++i) {
    std::uint64_t type, len;
    if (!h.name() || !h.be(4, type) || !h.count(len)) return false;
    const int ts = type_size(type);
    if (ts == 0 || len > h.file_size) return false;
    if (!h.take(static_cast<std::size_t>((len * ts + 3) / 4 * 4))) return false;
  }
  return true;
}

enum class Parse { kOk, kBad, kShort };

Parse parse(Header& h, std::string& error) {
  h.pos = 4;
  h.short_of_data = false;
  std::uint64_t numrecs, ndims, nvars;
  auto fail = [&](const char* what) {
    error = what;
    return h.short_of_data ? Parse::kShort : Parse::kBad;
  };
  if (!h.count(numrecs)) return fail("truncated netCDF header");
  if (!list_header(h, 0x0A, ndims)) return fail("corrupt netCDF dimension list");
  std::vector<std::uint64_t> dims;
  for (std::uint64_t i = 0; i < ndims; ++i) {
    std::uint64_t len;
    if (!h.name() || !h.count(len)) return fail("corrupt netCDF dimension");
    dims.push_back(len);
  }
  if (!attributes(h)) return fail("corrupt netCDF global attributes");
  if (!list_header(h, 0x0B, nvars)) return fail("corrupt netCDF variable list");
  struct Var {
    std::uint64_t begin, size;
    bool rec;
  };
  std::vector<Var> vars;
  std::uint64_t recsize = 0;
  for (std::uint64_t i = 0; i < nvars; ++i) {
    std::uint64_t nd, type, vsize, begin;
    if (!h.name() || !h.count(nd) || nd > 1024) return fail("corrupt netCDF variable");
    std::uint64_t elems = 1;
    bool rec = false;
    for (std::uint64_t k = 0; k < nd; ++k) {
      std::uint64_t id;
      if (!h.count(id) || id >= dims.size()) return fail("corrupt netCDF variable shape");
      if (dims[id] == 0 && k == 0) {
        rec = true;
        continue;
      }
      if (dims[id] != 0 && elems > h.file_size / dims[id] + 1)
        return fail("netCDF variable larger than the file");
      elems *= dims[id];
    }
    if (!attributes(h) || !h.be(4, type) || !h.count(vsize) || !h.be(h.version == 1 ? 4 : 8, begin))
      return fail("corrupt netCDF variable");
    const int ts = type_size(type);
    if (ts == 0) return fail("corrupt netCDF variable type");
    const std::uint64_t size = elems * ts;
    if (rec) recsize += (size + 3) / 4 * 4;
    vars.push_back({begin, size, rec});
  }
  std::size_t nrec = 0;
  for (const Var& v : vars) nrec += v.rec;
  if (nrec == 1)  // a single record variable is not padded
    for (const Var& v : vars)
      if (v.rec) recsize = v.size;
  if (numrecs == (h.version == 5 ? ~std::uint64_t(0) : 0xFFFFFFFFu)) numrecs = 0;  // streaming
  for (const Var& v : vars) {
    std::uint64_t end = v.begin + v.size;
    if (v.rec && numrecs > 0) {
      if (recsize && numrecs - 1 > h.file_size / recsize)
        return fail("netCDF record count larger than the file");
      end = v.begin + (numrecs - 1) * recsize + v.size;
    }
    if ((v.rec && numrecs == 0) || v.size == 0) continue;
    if (v.begin < h.pos || end > h.file_size) {
      error = "truncated netCDF file (data beyond the end of the file)";
      return Parse::kBad;
    }
  }
  return Parse::kOk;
}

}  // namespace

bool check_netcdf_classic(const std::string& path, std::string& error) {
  Header h;
  std::error_code ec;
  h.file_size = std::filesystem::file_size(path, ec);
  if (ec) {
    error = "cannot read the file size";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {0, 0, 0, 0};
  in.read(magic, 4);
  if (in.gcount() == 4 && static_cast<unsigned char>(magic[0]) == 0x89 && magic[1] == 'H')
    return true;
  if (in.gcount() < 4 || magic[0] != 'C' || magic[1] != 'D' || magic[2] != 'F' ||
      (magic[3] != 1 && magic[3] != 2 && magic[3] != 5)) {
    error = "no netCDF signature";
    return false;
  }
  h.version = magic[3];
  for (std::uint64_t want = 1 << 16;; want *= 4) {
    const std::uint64_t n = std::min(want, h.file_size);
    h.buf.assign(static_cast<std::size_t>(n), '\0');
    in.clear();
    in.seekg(0);
    in.read(h.buf.data(), static_cast<std::streamsize>(n));
    if (static_cast<std::uint64_t>(in.gcount()) != n) {
      error = "cannot read the file";
      return false;
    }
    Parse p = parse(h, error);
    if (p == Parse::kOk) return true;
    if (p == Parse::kBad || n == h.file_size) return false;
  }
}

}  // namespace geode::io
