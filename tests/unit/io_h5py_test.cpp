// Files from H5File and write_xdmf as another reader sees them: h5py checks the layout of
// docs/output.md (types, shapes, root attributes) and that every XDMF DataItem names a dataset of that
// shape and number type. Skipped where /usr/bin/python3 has no h5py.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "hvi/io/h5file.hpp"
#include "hvi/io/xdmf.hpp"
#include "test_support.hpp"

namespace {

using namespace hvi::io;

constexpr const char* kCheckScript = R"PY(
import sys
import xml.etree.ElementTree as ET
import h5py
import numpy as np

directory, name = sys.argv[1], sys.argv[2]
f = h5py.File(directory + "/" + name, "r")
assert f.attrs["time"] == 0.25 and isinstance(f.attrs["time"], np.floating), f.attrs["time"]
assert f.attrs["step"] == 40 and f.attrs["step"].dtype == np.int64
assert f.attrs["ranks"] == 1 and f.attrs["ranks"].dtype == np.int32
assert f.attrs["hvi_version"] == "0.1.0", repr(f.attrs["hvi_version"])
expected = {
    "particles/id": (np.uint64, (4,)),
    "particles/position": (np.float64, (4, 3)),
    "particles/body": (np.int32, (4,)),
    "particles/failed": (np.uint8, (4,)),
    "particles/fragment": (np.int64, (4,)),
    "mesh/node_position": (np.float64, (8, 3)),
    "mesh/connectivity": (np.int64, (1, 8)),
    "mesh/element_pressure": (np.float32, (1,)),
}
for path, (dtype, shape) in expected.items():
    assert f[path].dtype == dtype and f[path].shape == shape, (path, f[path].dtype, f[path].shape)
assert list(f["particles/id"][:]) == [10, 11, 12, 13]
assert f["particles/position"][2, 1] == 3.5
assert list(f["mesh/connectivity"][0]) == list(range(8))
assert bytes(f["deck/main.toml"][:]) == b"[run]\x00end_time = 1\n"

# uint64 ids are declared as Int 8, which ParaView reads without narrowing them to 32 bits.
types = {("Float", "8"): [np.float64], ("Int", "8"): [np.int64, np.uint64], ("Int", "4"): [np.int32],
         ("UChar", "1"): [np.uint8]}
items = ET.parse(directory + "/output.xdmf").getroot().iter("DataItem")
count = 0
for item in items:
    file, dataset = item.text.split(":")
    data = h5py.File(directory + "/" + file, "r")[dataset]
    dims = tuple(int(d) for d in item.get("Dimensions").split())
    assert data.shape == dims, (dataset, data.shape, dims)
    assert data.dtype in types[(item.get("NumberType"), item.get("Precision"))], (dataset, data.dtype)
    count += 1
assert count == 7, count
)PY";

bool have_h5py() { return std::system("/usr/bin/python3 -c 'import h5py' > /dev/null 2>&1") == 0; }

TEST(H5py, ReadsFieldOutputAndItsXdmf) {
  if (!have_h5py()) GTEST_SKIP() << "/usr/bin/python3 with h5py is not installed";
  const std::string dir = hvi::test::scratch_dir("io_h5py");
  {
    H5File file = H5File::create(dir + "/output_000001.h5", MPI_COMM_WORLD);
    file.write_attribute("/", "time", 0.25);
    file.write_attribute("/", "step", std::int64_t{40});
    file.write_attribute("/", "ranks", 1);
    file.write_attribute("/", "hvi_version", std::string("0.1.0"));
    file.write_rows<std::uint64_t>("/particles/id", std::vector<std::uint64_t>{10, 11, 12, 13});
    file.write_rows<std::int64_t>("/particles/vertex", std::vector<std::int64_t>{0, 1, 2, 3});
    std::vector<double> position(12);
    for (std::size_t i = 0; i < position.size(); ++i) position[i] = 0.5 * static_cast<double>(i);
    file.write_rows<double>("/particles/position", position, 3);
    file.write_rows<std::int32_t>("/particles/body", std::vector<std::int32_t>{0, 0, 1, 1});
    file.write_rows<std::uint8_t>("/particles/failed", std::vector<std::uint8_t>{0, 1, 0, 0});
    file.write_rows<std::int64_t>("/particles/fragment", std::vector<std::int64_t>{1, 1, 0, 2});
    file.write_rows<double>("/mesh/node_position", std::vector<double>(24, 1.0), 3);
    file.write_rows<std::int64_t>("/mesh/connectivity", std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6, 7}, 8);
    file.write_rows<float>("/mesh/element_pressure", std::vector<float>{3.0f});
    file.write_blob("/deck/main.toml", std::string("[run]\0end_time = 1\n", 19));
    file.close();
  }
  const XdmfGrid particles{"particles",
                           4,
                           0,
                           "/particles/position",
                           "/particles/vertex",
                           {{"id", "/particles/id", 1, XdmfNumber::UInt64},
                            {"body", "/particles/body", 1, XdmfNumber::Int32},
                            {"failed", "/particles/failed", 1, XdmfNumber::UInt8}},
                           {}};
  const XdmfGrid mesh{"mesh", 8, 1, "/mesh/node_position", "/mesh/connectivity", {}, {},
                      hvi::io::XdmfTopology::Hexahedron};
  write_xdmf(dir + "/output.xdmf", {{0.25, "output_000001.h5", {particles, mesh}}});

  const std::string script = dir + "/check.py";
  std::ofstream(script) << kCheckScript;
  const std::string log = dir + "/check.log";
  const int status = std::system(
      ("/usr/bin/python3 " + script + " " + dir + " output_000001.h5 > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  EXPECT_EQ(status, 0) << std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace
