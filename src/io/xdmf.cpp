#include "hvi/io/xdmf.hpp"

#include "hvi/core/error.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace hvi::io {

namespace {

struct NumberFormat {
  const char* type;
  int precision;  // bytes per value
};

NumberFormat format_of(XdmfNumber number) {
  switch (number) {
    case XdmfNumber::Float64: return {"Float", 8};
    case XdmfNumber::Int64: return {"Int", 8};
    // ParaView's XDMF readers narrow "UInt" 8 to 32 bits (every id from 2^32 up reads as
    // 4294967295); declared "Int" 8, HDF5 converts the uint64 values exactly below 2^63.
    case XdmfNumber::UInt64: return {"Int", 8};
    case XdmfNumber::Int32: return {"Int", 4};
    case XdmfNumber::UInt8: return {"UChar", 1};
  }
  throw std::logic_error("unknown XdmfNumber");
}

const char* attribute_type(const XdmfAttribute& attribute) {
  switch (attribute.components) {
    case 1: return "Scalar";
    case 3: return "Vector";
    case 6: return "Tensor6";
    default:
      throw std::invalid_argument("XDMF attribute '" + attribute.name + "' has " +
                                  std::to_string(attribute.components) + " components (want 1, 3 or 6)");
  }
}

// Names and file paths come from decks; '&', '<' or a quote would otherwise break the XML.
std::string escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// 17 significant digits read back as the same double, so ParaView's time values equal the `time`
// attributes in the HDF5 files exactly.
std::string exact(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

// Rank 1 for one component, [rows, components] otherwise, as H5File::write_rows lays them out.
std::string dimensions(std::int64_t rows, int components) {
  return components == 1 ? std::to_string(rows) : std::to_string(rows) + " " + std::to_string(components);
}

// An empty group is absent from the HDF5 file (docs/output.md), so a grid without items would
// reference datasets that do not exist.
bool has_items(const XdmfGrid& grid) {
  return grid.topology_type == XdmfTopology::Polyvertex ? grid.points > 0 : grid.cells > 0;
}

// The grids of `step` that have something to show.
std::vector<const XdmfGrid*> shown_grids(const XdmfStep& step) {
  std::vector<const XdmfGrid*> shown;
  for (const XdmfGrid& grid : step.grids) {
    if (has_items(grid)) shown.push_back(&grid);
  }
  return shown;
}

// Whether each step may be its lone grid instead of a spatial collection. ParaView's
// Xdmf3ReaderT and XDMFReader expect every step to be built like the first: a lone grid next to
// steps that are collections comes out empty. So the lone form is used only when every step
// shows one grid, the same one (a particle-only run stays a plain dataset in ParaView).
bool every_step_is_one_grid(const std::vector<XdmfStep>& steps) {
  const XdmfGrid* first = nullptr;
  for (const XdmfStep& step : steps) {
    const std::vector<const XdmfGrid*> shown = shown_grids(step);
    if (shown.empty()) continue;
    if (shown.size() > 1 || (first != nullptr && shown.front()->name != first->name)) return false;
    first = shown.front();
  }
  return true;
}

// Builds the document line by line, indenting by element depth.
class Document {
 public:
  std::string build(const std::vector<XdmfStep>& steps) {
    const bool lone_grids = every_step_is_one_grid(steps);
    line("<?xml version=\"1.0\" ?>");
    open("<Xdmf Version=\"3.0\">");
    open("<Domain>");
    open("<Grid Name=\"hvi\" GridType=\"Collection\" CollectionType=\"Temporal\">");
    for (std::size_t i = 0; i < steps.size(); ++i) step(steps[i], i, lone_grids);
    close("</Grid>");
    close("</Domain>");
    close("</Xdmf>");
    return std::move(text_);
  }

 private:
  void step(const XdmfStep& step, std::size_t index, bool lone_grids) {
    const std::vector<const XdmfGrid*> shown = shown_grids(step);
    if (shown.empty()) return;
    const std::string time = "<Time Value=\"" + exact(step.time) + "\"/>";
    const std::string file = escaped(step.file);
    if (lone_grids) {
      grid(*shown.front(), file, time);
      return;
    }
    open("<Grid Name=\"step_" + std::to_string(index) +
         "\" GridType=\"Collection\" CollectionType=\"Spatial\">");
    line(time);
    for (const XdmfGrid* each : shown) grid(*each, file, "");
    close("</Grid>");
  }

  // `time` is the Time element when this grid stands for its whole step, else empty.
  void grid(const XdmfGrid& grid, const std::string& file, const std::string& time) {
    open("<Grid Name=\"" + escaped(grid.name) + "\" GridType=\"Uniform\">");
    if (!time.empty()) line(time);
    if (grid.topology_type == XdmfTopology::Polyvertex) {
      open("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + std::to_string(grid.points) +
           "\" NodesPerElement=\"1\">");
      data_item(dimensions(grid.points, 1), XdmfNumber::Int64, file, grid.topology);
      close("</Topology>");
    } else {
      open("<Topology TopologyType=\"Hexahedron\" NumberOfElements=\"" + std::to_string(grid.cells) + "\">");
      data_item(dimensions(grid.cells, 8), XdmfNumber::Int64, file, grid.topology);
      close("</Topology>");
    }
    open("<Geometry GeometryType=\"XYZ\">");
    data_item(dimensions(grid.points, 3), XdmfNumber::Float64, file, grid.geometry);
    close("</Geometry>");
    for (const XdmfAttribute& each : grid.point_attributes) attribute(each, "Node", grid.points, file);
    // A Polyvertex grid has one element per point.
    const std::int64_t elements = grid.topology_type == XdmfTopology::Polyvertex ? grid.points : grid.cells;
    for (const XdmfAttribute& each : grid.cell_attributes) attribute(each, "Cell", elements, file);
    close("</Grid>");
  }

  void attribute(const XdmfAttribute& attribute, const char* center, std::int64_t rows,
                 const std::string& file) {
    open("<Attribute Name=\"" + escaped(attribute.name) + "\" AttributeType=\"" + attribute_type(attribute) +
         "\" Center=\"" + center + "\">");
    data_item(dimensions(rows, attribute.components), attribute.number, file, attribute.dataset);
    close("</Attribute>");
  }

  void data_item(const std::string& dims, XdmfNumber number, const std::string& file,
                 const std::string& dataset) {
    const NumberFormat format = format_of(number);
    line("<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + format.type + "\" Precision=\"" +
         std::to_string(format.precision) + "\" Format=\"HDF\">" + file + ":" + escaped(dataset) +
         "</DataItem>");
  }

  void line(const std::string& content) {
    text_.append(2 * static_cast<std::size_t>(depth_), ' ');
    text_ += content;
    text_ += '\n';
  }
  void open(const std::string& tag) {
    line(tag);
    ++depth_;
  }
  void close(const std::string& tag) {
    --depth_;
    line(tag);
  }

  std::string text_;
  int depth_ = 0;
};

}  // namespace

void write_xdmf(const std::string& path, const std::vector<XdmfStep>& steps) {
  const std::string text = Document().build(steps);
  // Written aside and renamed over the old file, so a reader (or a crash) never sees half of it.
  const std::string temporary = path + ".tmp";
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw WriteError(temporary + ": cannot write XDMF file" + errno_cause());
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw WriteError(path + ": cannot replace XDMF file (" + error.message() + ")");
}

}  // namespace hvi::io
