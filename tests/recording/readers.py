"""Independent readers of a droplet-rig recording: Foxglove's `mcap` +
`mcap-ros2-support` decodes every message, checking every chunk's CRC;
`rosbags` opens the file, lists its topics and deserializes every message.
Prints one JSON object."""
import json
import sys
from pathlib import Path

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader

path = sys.argv[1]
out = {"mcap": {}, "rosbags": {}, "last": {}}
with open(path, "rb") as f:
    reader = make_reader(f, validate_crcs=True, decoder_factories=[DecoderFactory()])
    profile = reader.get_header().profile
    for schema, channel, message, m in reader.iter_decoded_messages(log_time_order=False):
        out["mcap"][channel.topic] = out["mcap"].get(channel.topic, 0) + 1
        t = channel.topic
        if t.endswith("/shells"):
            out["last"][t] = {"front": m.front_transverse_m_s, "rear": m.rear_longitudinal_m_s,
                              "converged": m.converged, "spall": m.spall, "cavitation": m.cavitation}
        elif t.endswith("/pulse"):
            out["last"][t] = {"energy_j": m.energy_j, "intensity_w_m2": m.intensity_w_m2,
                              "duration_s": m.duration_s, "wavelength_m": m.wavelength_m}
        elif t.endswith("/image_raw"):
            data = bytes(m.data)
            out["last"][t] = {"width": m.width, "height": m.height, "encoding": m.encoding,
                              "dark": sum(1 for b in data if b == 0), "n": len(data),
                              "frame_id": m.header.frame_id,
                              "stamp_ns": m.header.stamp.sec * 10**9 + m.header.stamp.nanosec}
        elif t.endswith("/particles"):
            out["last"][t] = {"points": m.width * m.height, "fields": [x.name for x in m.fields],
                              "bytes": len(bytes(m.data))}
        elif t.endswith("/axial_profile"):
            out["last"][t] = {"t_star": m.t_star, "bins": len(m.x_over_r),
                              "max_pressure_pa": max(m.pressure_pa) if len(m.pressure_pa) else None}
        elif t.endswith("/trigger"):
            out["last"].setdefault(t, []).append(m.energy_j)
        elif t.endswith("/status"):
            out["last"][t] = {"state": m.state}
out["profile"] = profile
with AnyReader([Path(path)]) as rd:
    n = 0
    for c in rd.connections:
        out["rosbags"][c.topic] = [c.msgtype, c.msgcount]
    for conn, _, raw in rd.messages():
        rd.deserialize(raw, conn.msgtype)
        n += 1
    out["rosbags_decoded"] = n
print(json.dumps(out))
