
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
