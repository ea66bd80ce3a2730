// Malformed inputs: each must give exit 2, exactly one line on stderr naming the file, nothing on
// stdout, no output file, and no crash (issue 2, "Done when").
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "tests/cli/run_geode.h"

namespace fs = std::filesystem;
using geode::test::run_geode;

namespace {

struct BadCase {
  std::string name;     // file name in the case folder (its extension selects the reader)
  std::string command;  // "cad" (info + mesh) or "mesh" (quality)
  std::string content;  // file content; "<dir>" makes a directory, "<missing>" makes nothing
};

std::string random_bytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (auto& c : s) c = static_cast<char>(rng() & 0xff);
  return s;
}

std::string head_of(const fs::path& p, double fraction) {
  std::string s = geode::test::slurp(p);
  return s.substr(0, static_cast<std::size_t>(static_cast<double>(s.size()) * fraction));
}

const char* kStepNoSolid =
    "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('no solid'),'2;1');\n"
    "FILE_NAME('p.step','2026-01-01T00:00:00',(''),(''),'','','');\n"
    "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n"
    "#1=CARTESIAN_POINT('',(0.,0.,0.));\nENDSEC;\nEND-ISO-10303-21;\n";

const char* kStepGarbageEntity =
    "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\n"
    "FILE_NAME('g.step','2026-01-01T00:00:00',(''),(''),'','','');\n"
    "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n"
    "#1=MANIFOLD_SOLID_BREP('',#2);\n#2=CLOSED_SHELL('',(#3));\n#3=%%garbage(((;\n"
    "ENDSEC;\nEND-ISO-10303-21;\n";

const char* kMshOutOfRange =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 8 1 8\n3 1 0 8\n1\n2\n3\n4\n5\n6\n7\n8\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n$EndNodes\n"
    "$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 7 99\n$EndElements\n";

const char* kMshNegativeCount =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 -8 1 8\n$EndNodes\n";

const char* kInpOutOfRange =
    "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n5, 0, 0, 1\n6, 1, 0, 1\n7, 1, 1, 1\n"
    "8, 0, 1, 1\n*ELEMENT, TYPE=C3D8, ELSET=B1\n1, 1, 2, 3, 4, 5, 6, 7, 42\n";

const char* kInpShortElement =
    "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n*ELEMENT, TYPE=C3D8, ELSET=B1\n1, 1, 2, 3\n";

const char* kVtuOutOfRange =
    "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
    "<UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n"
    "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
    "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1</DataArray></Points>\n"
    "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 77"
    "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">8</DataArray>\n"
    "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray></Cells>\n"
    "</Piece></UnstructuredGrid></VTKFile>\n";

std::vector<BadCase> bad_cases() {
  const fs::path sample = fs::path(GEODE_SAMPLE_DIR) / "cylinder.step";
  const fs::path data = GEODE_TEST_DATA;
  std::vector<BadCase> c = {
      {"missing.step", "cad", "<missing>"},
      {"folder.step", "cad", "<dir>"},
      {"empty.step", "cad", ""},
      {"empty.igs", "cad", ""},
      {"empty.brep", "cad", ""},
      {"random.step", "cad", random_bytes(4096, 1)},
      {"random.igs", "cad", random_bytes(4096, 2)},
      {"random.brep", "cad", random_bytes(4096, 3)},
      {"truncated.step", "cad", head_of(sample, 0.4)},
      {"no_solid.step", "cad", kStepNoSolid},
      {"garbage_entity.step", "cad", kStepGarbageEntity},
      {"face_only.step", "cad", geode::test::slurp(data / "face_only.step")},
      {"open_shell.step", "cad", geode::test::slurp(data / "open_shell.step")},
      {"open_shell.brep", "cad", geode::test::slurp(data / "open_shell.brep")},
      {"model.txt", "cad", kStepNoSolid},
      {"no_extension", "cad", geode::test::slurp(sample)},
      {"step_in_iges.igs", "cad", geode::test::slurp(sample)},
      {"iges_lines.igs", "cad",
       std::string(72, 'x') + "S      1\n" + std::string(72, 'y') + "G      1\n"},
      {"brep_header.brep", "cad", "DBRep_DrawableShape\n\nCASCADE Topology V1, (c) Matra-Datavision\n"
                                  "Locations 3\n1\n garbage\n"},
      {"missing.vtu", "mesh", "<missing>"},
      {"empty.vtu", "mesh", ""},
      {"random.vtu", "mesh", random_bytes(2048, 4)},
      {"truncated.vtu", "mesh", std::string(kVtuOutOfRange).substr(0, 200)},
      {"out_of_range.vtu", "mesh", kVtuOutOfRange},
      {"empty.msh", "mesh", ""},
      {"random.msh", "mesh", random_bytes(2048, 5)},
      {"out_of_range.msh", "mesh", kMshOutOfRange},
      {"negative_count.msh", "mesh", kMshNegativeCount},
      {"out_of_range.inp", "mesh", kInpOutOfRange},
      {"short_element.inp", "mesh", kInpShortElement},
      {"random.exo", "mesh", random_bytes(2048, 6)},
      {"empty.exo", "mesh", ""},
      {"mesh.xyz", "mesh", "0 0 0\n"},
      {"folder.vtu", "mesh", "<dir>"},
  };
  return c;
}

void make_case(const BadCase& c, const fs::path& path) {
  if (c.content == "<missing>") return;
  if (c.content == "<dir>") { fs::create_directories(path); return; }
  std::ofstream(path, std::ios::binary) << c.content;
}

void expect_clean_failure(const geode::test::RunResult& r, const std::string& file,
                          const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(r.signal, 0) << "killed by a signal";
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out.substr(0, 300);
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
}

}  // namespace

TEST(BadInput, EveryMalformedFileGivesExit2OneLineAndNoOutput) {
  ASSERT_TRUE(fs::exists(fs::path(GEODE_SAMPLE_DIR) / "cylinder.step"))
      << "the sample models are built with the project";
  const auto cases = bad_cases();
  EXPECT_GE(cases.size(), 25u);
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path dir = geode::test::fresh_dir("bad_" + c.name);
    const fs::path in = dir / c.name;
    make_case(c, in);
    const fs::path json = dir / "summary.json";
    const fs::path mesh = dir / "out.vtu";
    if (c.command == "cad") {
      expect_clean_failure(run_geode({"info", in.string(), "--json", json.string()}, dir),
                           c.name, "info");
      expect_clean_failure(run_geode({"mesh", in.string(), "-o", mesh.string()}, dir), c.name,
                           "mesh");
    } else {
      expect_clean_failure(run_geode({"quality", in.string(), "--json", json.string()}, dir),
                           c.name, "quality");
    }
    EXPECT_FALSE(fs::exists(json));
    EXPECT_FALSE(fs::exists(mesh));
    // No temporary file is left behind either.
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      EXPECT_TRUE(n == c.name || n == "stdout.txt" || n == "stderr.txt") << "left behind: " << n;
    }
    fs::remove_all(dir);
  }
}
