"""Read a droplet-rig .rrd back with rerun-sdk 0.36.3 (an independent
reader): entity paths, timelines, rows per entity on the index timeline
(argument 2, default `sim_time`), and the last logged value of each scalar
entity along it. Prints one JSON object."""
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
rows, last = {}, {}
for col in df.columns:
    name = str(col)
    if ":" not in name:
        continue
    entity = name.split(":")[0]
    s = df[col].dropna()
    rows[name] = int(len(s))
    if name.endswith(":Scalars:scalars") and len(s):
        ordered = df.dropna(subset=[col]).sort_values(index)[col]
        v = list(ordered.iloc[-1])
        last[entity] = float(v[0]) if v and not math.isnan(v[0]) else None
out["rows"] = rows
out["last_scalar"] = last
print(json.dumps(out))
