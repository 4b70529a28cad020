"""Read a droplet-rig .rrd back with rerun-sdk 0.36.3 (an independent
reader): entity paths, timelines, rows per entity on the index timeline
(argument 2, default `sim_time`), the last logged value of each scalar
entity along it, and for each image entity the index values it was
logged at and its last size. Prints one JSON object."""
import json
import math
import sys

from rerun.experimental import RrdReader

path = sys.argv[1]
index = sys.argv[2] if len(sys.argv) > 2 else "sim_time"
store = RrdReader(path).stream().collect()
schema = store.schema()
out = {"entities": sorted(str(e) for e in schema.entity_paths())}
df = store.reader(index=index).to_pandas()
out["columns"] = [str(c) for c in df.columns]
out["timelines"] = [c for c in out["columns"] if ":" not in c]
rows, last, images = {}, {}, {}
for col in df.columns:
    name = str(col)
    if ":" not in name:
        continue
    entity = name.split(":")[0]
    s = df[col].dropna()
    rows[name] = int(len(s))
    if name.endswith(":Image:format") and len(s):
        ordered = df.dropna(subset=[col]).sort_values(index)
        fmt = ordered[col].iloc[-1]
        fmt = fmt[0] if hasattr(fmt, "__len__") and not isinstance(fmt, dict) else fmt
        images[entity] = {"at": [int(getattr(t, "value", t)) for t in ordered[index]],
                          "width": int(fmt["width"]), "height": int(fmt["height"])}
    if name.endswith(":Scalars:scalars") and len(s):
        ordered = df.dropna(subset=[col]).sort_values(index)[col]
        v = list(ordered.iloc[-1])
        last[entity] = float(v[0]) if v and not math.isnan(v[0]) else None
out["rows"] = rows
out["last_scalar"] = last
out["images"] = images
print(json.dumps(out))
