#include <fmt/format.h>

#include "io/snapshot_layout.hpp"

namespace tribosph::io {
namespace {

std::string data_item(const SnapshotEntry& e, const char* dataset, std::size_t components,
                      bool integer) {
    const std::string dims = components == 1 ? fmt::format("{}", e.n_particles)
                                             : fmt::format("{} {}", e.n_particles, components);
    return fmt::format(
        "          <DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">"
        "{}:/{}</DataItem>\n",
        dims, integer ? "Int" : "Float", integer ? 4 : 8, e.file, dataset);
}

}  // namespace

std::string xdmf_series(const std::vector<SnapshotEntry>& entries) {
    std::string out =
        "<?xml version=\"1.0\" ?>\n"
        "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
        "<!-- tribosph particle snapshots: open this file in ParaView (Xdmf reader) -->\n"
        "<Xdmf Version=\"2.0\">\n"
        "  <Domain>\n"
        "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& e : entries) {
        out += fmt::format("      <Grid Name=\"step_{}\" GridType=\"Uniform\">\n", e.step);
        out += fmt::format("        <Time Value=\"{:.17g}\"/>\n", e.time_s);
        out += fmt::format(
            "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" "
            "NodesPerElement=\"1\"/>\n",
            e.n_particles);
        out += "        <Geometry GeometryType=\"XYZ\">\n";
        out += data_item(e, kSnapshotPositions, 3, false);
        out += "        </Geometry>\n";
        for (const auto& f : kSnapshotFields) {
            out += fmt::format(
                "        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n", f.name,
                f.components == 3 ? "Vector" : "Scalar");
            out += data_item(e, f.name, f.components, f.integer);
            out += "        </Attribute>\n";
        }
        out += "      </Grid>\n";
    }
    out += "    </Grid>\n  </Domain>\n</Xdmf>\n";
    return out;
}

}  // namespace tribosph::io
