#include "qualisys_schema.hpp"

namespace softafford::qualisys {

std::shared_ptr<const ParameterSchema> qualisysSchema() {
  static const std::shared_ptr<const ParameterSchema> schema = [] {
    auto s = std::make_shared<ParameterSchema>();
    s->string("host").defaultValue("127.0.0.1").doc("QTM RT server address (name or IP)");
    s->integer("port").defaultValue(22223).range(1, 65535).doc(
        "QTM RT little-endian port (QTM's base port + 1)");
    s->any("labels").optional().doc(
        "QTM 3D label of each pipeline marker, in pipeline order (a list of strings); required "
        "with component 3D, not allowed with 3DNoLabels");
    s->choice("component", {"3D", "3DNoLabels"})
        .defaultValue("3D")
        .doc(
            "3D: labelled markers (QTM's AIM labels, mapped by `labels`); 3DNoLabels: unlabelled "
            "markers, each pipeline marker taking the nearest one within association_gate of "
            "where it was last seen (its rest position first)");
    s->real("association_gate")
        .defaultValue(0.005)
        .greaterThan(0)
        .unit("m")
        .doc(
            "3DNoLabels: largest distance (tissue frame) between a marker's expected position and "
            "the unlabelled marker taken for it; none closer: invalid in that frame");
    s->integer("frequency")
        .defaultValue(100)
        .range(0, 10000)
        .unit("Hz")
        .doc("requested stream rate (StreamFrames Frequency:N); 0 streams all frames");
    s->realVector("rotation", 9, 9)
        .defaultValue(std::vector<double>{1, 0, 0, 0, 1, 0, 0, 0, 1})
        .doc("R, row-major 3x3: p_tissue = R p_mocap + t (a proper rotation)");
    s->realVector("translation", 3, 3)
        .defaultValue(std::vector<double>{0, 0, 0})
        .unit("m")
        .doc("t: the mocap origin in the tissue frame");
    s->real("connect_timeout")
        .defaultValue(2.0)
        .greaterThan(0)
        .unit("s")
        .doc("bound on connecting, on each reply of the handshake and on the first frame");
    s->real("frame_timeout")
        .defaultValue(0.5)
        .greaterThan(0)
        .unit("s")
        .doc("no packet for this long: the connection is dropped and re-established");
    s->real("reconnect_min")
        .defaultValue(0.1)
        .greaterThan(0)
        .unit("s")
        .doc("first back-off before reconnecting (doubles per failed attempt)");
    s->real("reconnect_max")
        .defaultValue(2.0)
        .greaterThan(0)
        .unit("s")
        .doc("longest back-off between reconnection attempts");
    s->integer("max_packet_size")
        .defaultValue(1 << 20)
        .range(64, 1 << 26)
        .doc("bytes: a larger packet is rejected and the connection re-established");
    return s;
  }();
  return schema;
}

}  // namespace softafford::qualisys
