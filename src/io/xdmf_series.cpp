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

std::string temporal_collection(const std::vector<SnapshotEntry>& entries, const char* name,
                                const char* geometry) {
    std::string out = fmt::format(
        "    <Grid Name=\"{}\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", name);
    for (const auto& e : entries) {
        out += fmt::format("      <Grid Name=\"step_{}\" GridType=\"Uniform\">\n", e.step);
        out += fmt::format("        <Time Value=\"{:.17g}\"/>\n", e.time_s);
        out += fmt::format(
            "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" "
            "NodesPerElement=\"1\"/>\n",
            e.n_particles);
        out += "        <Geometry GeometryType=\"XYZ\">\n";
        out += data_item(e, geometry, 3, false);
        out += "        </Geometry>\n";
        auto attribute = [&](const char* field, std::size_t components, bool integer) {
            out += fmt::format(
                "        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n", field,
                components == 3 ? "Vector" : "Scalar");
            out += data_item(e, field, components, integer);
            out += "        </Attribute>\n";
        };
        for (const auto& f : kSnapshotFields) attribute(f.name, f.components, f.integer);
        if (e.periodic) attribute(kSnapshotImages, 3, true);
        out += "      </Grid>\n";
    }
    out += "    </Grid>\n";
    return out;
}

}  // namespace

std::string xdmf_series(const std::vector<SnapshotEntry>& entries) {
    std::string out =
        "<?xml version=\"1.0\" ?>\n"
        "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
        "<!-- tribosph particle snapshots: open this file in ParaView (Xdmf reader) -->\n"
        "<Xdmf Version=\"2.0\">\n"
        "  <Domain>\n";
    out += temporal_collection(entries, "particles", kSnapshotPositions);
    // A series is periodic whole or not at all (a restart keeps the model).
    if (!entries.empty() && entries.front().periodic)
        out += temporal_collection(entries, "particles_unwrapped", kSnapshotUnwrapped);
    out += "  </Domain>\n</Xdmf>\n";
    return out;
}

}  // namespace tribosph::io
