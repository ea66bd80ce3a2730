#include "mesher/volume/geode/tet_mesher.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <tetgen.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace geode {
namespace {

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

std::string switches(const TetMeshOptions& opt) {
  // p: piecewise linear complex; Y: no Steiner points on the boundary; z: 0-based; Q: quiet.
  char buf[128];
  std::string s = "pYzQ";
  if (opt.min_dihedral_deg > 0)
    std::snprintf(buf, sizeof buf, "q%.6g/%.6g", opt.radius_edge_ratio, opt.min_dihedral_deg);
  else
    std::snprintf(buf, sizeof buf, "q%.6g", opt.radius_edge_ratio);
  s += buf;
  if (opt.max_volume > 0) {
    std::snprintf(buf, sizeof buf, "a%.17g", opt.max_volume);
    s += buf;
  }
  return s;
}

// In the child: run TetGen and stream the result to fd as
// [int64 #points][#points*3 doubles][int64 #tets][#tets*4 int32]. Never returns.
[[noreturn]] void child_main(const TetMeshInput& in, const TetMeshOptions& opt, int fd) {
  int devnull = ::open("/dev/null", O_WRONLY);
  if (devnull >= 0) { ::dup2(devnull, 1); ::dup2(devnull, 2); }
  tetgenio tin, tout;
  tin.firstnumber = 0;
  tin.numberofpoints = static_cast<int>(in.points.size() / 3);
  tin.pointlist = new REAL[in.points.size()];  // tetgenio frees with delete[]
  std::memcpy(tin.pointlist, in.points.data(), in.points.size() * sizeof(double));
  const int nt = static_cast<int>(in.triangles.size() / 3);
  tin.numberoffacets = nt;
  tin.facetlist = new tetgenio::facet[nt];
  for (int t = 0; t < nt; ++t) {
    tetgenio::facet& f = tin.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) f.polygonlist[0].vertexlist[k] = in.triangles[3 * t + k];
  }
  std::string sw = switches(opt);
  try {
    tetrahedralize(sw.data(), &tin, &tout);
  } catch (...) {
    ::_exit(10);
  }
  std::int64_t np = tout.numberofpoints, ntet = tout.numberoftetrahedra;
  bool ok = write_all(fd, &np, sizeof np) &&
            write_all(fd, tout.pointlist, static_cast<std::size_t>(np) * 3 * sizeof(double)) &&
            write_all(fd, &ntet, sizeof ntet);
  for (std::int64_t t = 0; ok && t < ntet; ++t) {
    std::int32_t q[4];
    for (int k = 0; k < 4; ++k) q[k] = tout.tetrahedronlist[4 * t + k];
    ok = write_all(fd, q, sizeof q);
  }
  ::close(fd);
  ::_exit(ok ? 0 : 11);
}

// Reads everything the child writes until EOF or the deadline.
bool read_until_eof(int fd, std::string& data, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char buf[1 << 16];
  for (;;) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                    deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) continue;
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;  // EOF (or error: the exit status tells)
    data.append(buf, static_cast<std::size_t>(n));
  }
}

Status decode(const std::string& data, const TetMeshInput& in, TetMeshOutput& out) {
  std::size_t pos = 0;
  auto take = [&](void* dst, std::size_t n) {
    if (pos + n > data.size()) return false;
    std::memcpy(dst, data.data() + pos, n);
    pos += n;
    return true;
  };
  std::int64_t np = 0, nt = 0;
  if (!take(&np, sizeof np) || np < 0) return Status::Failed("TetGen: truncated output");
  out.points.resize(static_cast<std::size_t>(np) * 3);
  if (!take(out.points.data(), out.points.size() * sizeof(double)) || !take(&nt, sizeof nt) ||
      nt < 0)
    return Status::Failed("TetGen: truncated output");
  out.tets.resize(static_cast<std::size_t>(nt) * 4);
  if (!take(out.tets.data(), out.tets.size() * sizeof(std::int32_t)))
    return Status::Failed("TetGen: truncated output");
  if (nt == 0) return Status::Failed("TetGen made no tetrahedra (is the void surface closed?)");
  if (out.points.size() < in.points.size() ||
      std::memcmp(out.points.data(), in.points.data(), in.points.size() * sizeof(double)) != 0)
    return Status::Failed("TetGen changed the void's boundary points");
  for (Index v : out.tets)
    if (v < 0 || static_cast<std::size_t>(v) * 3 >= out.points.size())
      return Status::Failed("TetGen returned a tet with an out-of-range node");
  return Status::Ok();
}

}  // namespace

Status tetrahedralize_void(const TetMeshInput& in, const TetMeshOptions& opt, TetMeshOutput& out,
                           const Context&) {
  out = {};
  if (in.points.size() % 3 != 0 || in.triangles.size() % 3 != 0 || in.triangles.size() < 12)
    return Status::Failed("tet mesher: the void surface needs points by 3 and >= 4 triangles");
  for (Index v : in.triangles)
    if (v < 0 || static_cast<std::size_t>(v) * 3 >= in.points.size())
      return Status::Failed("tet mesher: a triangle has an out-of-range node");
  int fds[2];
  if (::pipe(fds) != 0) return Status::Internal("tet mesher: pipe() failed");
  std::fflush(nullptr);
  pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]); ::close(fds[1]);
    return Status::Internal("tet mesher: fork() failed");
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(in, opt, fds[1]);
  }
  ::close(fds[1]);
  std::string data;
  const bool finished = read_until_eof(fds[0], data, opt.timeout_s);
  ::close(fds[0]);
  if (!finished) ::kill(pid, SIGKILL);
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {}
  if (!finished)
    return Status::Failed("TetGen did not finish within " + std::to_string(opt.timeout_s) + " s");
  if (WIFSIGNALED(st))
    return Status::Failed("TetGen crashed (signal " + std::to_string(WTERMSIG(st)) +
                          "): the void surface is probably self-intersecting");
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
    return Status::Failed("TetGen failed (exit " + std::to_string(WEXITSTATUS(st)) + ")");
  return decode(data, in, out);
}

}  // namespace geode
