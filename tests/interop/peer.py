"""An independent ROS 2 peer for droplet-rig: Eclipse Cyclone DDS (Python),
loopback only. Triggers shots by topic and by service (Cyclone service
mapping), receives LaserPulse and ShellVelocities, checks their values, reads
the topic and type names a ROS 2 tool would see, and sends an out-of-range
request. `parameters NODE` calls NODE's parameter services as an
rmw_cyclonedds client and lists the types announced on /clock;
`clock_types SECONDS` only lists those. Prints one
JSON line with the results; exits non-zero on failure."""

import json
import math
import os
import sys
import time
import types
from dataclasses import dataclass

os.environ.setdefault("CYCLONEDDS_URI", "file://" + os.path.join(os.path.dirname(__file__), "cyclonedds.xml"))

from cyclonedds.builtin import BuiltinDataReader, BuiltinTopicDcpsPublication, BuiltinTopicDcpsSubscription  # noqa: E402
from cyclonedds.core import Qos, Policy  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl.types import array, float64, int32, int64, sequence, uint8, uint32, uint64  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402


@dataclass
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: int32
    nanosec: uint32


@dataclass
class Header(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time
    frame_id: str


@dataclass
class FireTrigger(IdlStruct, typename="droplet_rig_msgs::msg::dds_::FireTrigger_"):
    energy_j: float64


@dataclass
class LaserPulse(IdlStruct, typename="droplet_rig_msgs::msg::dds_::LaserPulse_"):
    header: Header
    shot_id: uint64
    droplet_id: uint64
    energy_j: float64
    wavelength_m: float64
    duration_s: float64
    focal_diameter_m: float64
    intensity_w_m2: float64
    fluence_on_droplet_j_m2: float64
    pointing_offset_m: float64
    polarization: uint8
    e_field_angle_rad: float64


@dataclass
class ShellVelocities(IdlStruct, typename="droplet_rig_msgs::msg::dds_::ShellVelocities_"):
    header: Header
    shot_id: uint64
    front_transverse_m_s: float64
    rear_longitudinal_m_s: float64
    converged: bool
    cavitation: bool
    spall: bool
    rear_cap_half_angle_rad: float64
    ring_mass_fraction: float64
    rear_thinnest_wall_ratio: float64
    front_thinnest_wall_ratio: float64
    front_azimuthal_contrast: float64
    rear_azimuthal_contrast: float64
    e_field_angle_rad: float64
    geometry: str


@dataclass
class TargetStatus(IdlStruct, typename="droplet_rig_msgs::msg::dds_::TargetStatus_"):
    header: Header
    shot_id: uint64
    state: str
    progress: float64
    message: str


@dataclass
class ParameterValue(IdlStruct, typename="rcl_interfaces::msg::dds_::ParameterValue_"):
    type: uint8
    bool_value: bool
    integer_value: int64
    double_value: float64
    string_value: str
    byte_array_value: sequence[uint8]
    bool_array_value: sequence[bool]
    integer_array_value: sequence[int64]
    double_array_value: sequence[float64]
    string_array_value: sequence[str]


@dataclass
class GetParametersResponse(IdlStruct, typename="rcl_interfaces::srv::dds_::GetParameters_Response_"):
    values: sequence[ParameterValue]


# The rcl_interfaces messages of the parameter services; their requests and
# replies in the Cyclone mapping are built by `cyclone_service` below.
@dataclass
class Parameter(IdlStruct, typename="rcl_interfaces::msg::dds_::Parameter_"):
    name: str
    value: ParameterValue


@dataclass
class SetParametersResult(IdlStruct, typename="rcl_interfaces::msg::dds_::SetParametersResult_"):
    successful: bool
    reason: str


@dataclass
class FloatingPointRange(IdlStruct, typename="rcl_interfaces::msg::dds_::FloatingPointRange_"):
    from_value: float64
    to_value: float64
    step: float64


@dataclass
class IntegerRange(IdlStruct, typename="rcl_interfaces::msg::dds_::IntegerRange_"):
    from_value: int64
    to_value: int64
    step: uint64


@dataclass
class ParameterDescriptor(IdlStruct, typename="rcl_interfaces::msg::dds_::ParameterDescriptor_"):
    name: str
    type: uint8
    description: str
    additional_constraints: str
    read_only: bool
    dynamic_typing: bool
    floating_point_range: sequence[FloatingPointRange]
    integer_range: sequence[IntegerRange]


@dataclass
class ListParametersResult(IdlStruct, typename="rcl_interfaces::msg::dds_::ListParametersResult_"):
    names: sequence[str]
    prefixes: sequence[str]


def cyclone_service(srv, request, response):
    """The request and reply types of rcl_interfaces/srv/`srv` in the Cyclone
    mapping: the client's guid and the sequence number, then the fields."""
    def part(which, fields):
        ann = {"client_guid": uint64, "seq": int64, **fields}
        cls = types.new_class(f"{srv}{which}", (IdlStruct,),
                              {"typename": f"rcl_interfaces::srv::dds_::{srv}_{which}_"},
                              lambda ns: ns.update(__annotations__=ann, __module__=__name__))
        return dataclass(cls)
    return part("Request", request), part("Response", response)


LIST_PARAMETERS = cyclone_service("ListParameters", {"prefixes": sequence[str], "depth": uint64},
                                  {"result": ListParametersResult})
DESCRIBE_PARAMETERS = cyclone_service("DescribeParameters", {"names": sequence[str]},
                                      {"descriptors": sequence[ParameterDescriptor]})
GET_PARAMETERS = cyclone_service("GetParameters", {"names": sequence[str]}, {"values": sequence[ParameterValue]})
SET_PARAMETERS = cyclone_service("SetParameters", {"parameters": sequence[Parameter]},
                                 {"results": sequence[SetParametersResult]})


@dataclass
class Image(IdlStruct, typename="sensor_msgs::msg::dds_::Image_"):
    header: Header
    height: uint32
    width: uint32
    encoding: str
    is_bigendian: uint8
    step: uint32
    data: sequence[uint8]


@dataclass
class SettingStatistics(IdlStruct, typename="droplet_rig_msgs::msg::dds_::SettingStatistics_"):
    header: Header
    energy_j: float64
    delay_s: float64
    samples: uint32
    front_transverse_mean_m_s: float64
    front_transverse_std_m_s: float64
    rear_longitudinal_mean_m_s: float64
    rear_longitudinal_std_m_s: float64


@dataclass
class Gid(IdlStruct, typename="rmw_dds_common::msg::dds_::Gid_"):
    data: array[uint8, 16]


@dataclass
class NodeEntitiesInfo(IdlStruct, typename="rmw_dds_common::msg::dds_::NodeEntitiesInfo_"):
    node_namespace: str
    node_name: str
    reader_gid_seq: sequence[Gid]
    writer_gid_seq: sequence[Gid]


@dataclass
class ParticipantEntitiesInfo(IdlStruct, typename="rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_"):
    gid: Gid
    node_entities_info_seq: sequence[NodeEntitiesInfo]


@dataclass
class FireRequest(IdlStruct, typename="droplet_rig_msgs::srv::dds_::Fire_Request_"):
    client_guid: uint64
    seq: int64
    energy_j: float64


@dataclass
class FireResponse(IdlStruct, typename="droplet_rig_msgs::srv::dds_::Fire_Response_"):
    client_guid: uint64
    seq: int64
    accepted: bool
    shot_id: uint64
    message: str


def fail(msg, **extra):
    print(json.dumps({"ok": False, "error": msg, **extra}))
    sys.exit(1)


def wait_for(reader, pred, timeout_s):
    end = time.time() + timeout_s
    while time.time() < end:
        for s in reader.take(N=100):
            if pred(s):
                return s
        time.sleep(0.02)
    return None


def burst(req, rep, result, n=1000):
    """Send n service requests as fast as possible; every one must be
    answered, accepted or refused with a reason."""
    guid = 0xB0B
    sent = {}
    t0 = time.time()
    for k in range(n):
        sent[k] = time.time()
        req.write(FireRequest(client_guid=guid, seq=k, energy_j=1.0e-3))
    answers, latency, accepted, refused = {}, [], 0, 0
    end = time.time() + 60
    while len(answers) < n and time.time() < end:
        for s in rep.take(N=500):
            if s.client_guid == guid and s.seq not in answers:
                answers[s.seq] = s
                latency.append(time.time() - sent[s.seq])
                if s.accepted:
                    accepted += 1
                elif s.message.startswith("the rig is busy"):
                    refused += 1
        time.sleep(0.005)
    if len(answers) < n:
        missing = sorted(set(range(n)) - set(answers))
        fail("not every request of the burst was answered", answered=len(answers),
             missing_seqs=missing[:20], last_answer_s=max(latency) if latency else None)
    latency.sort()
    result["burst"] = {"requests": n, "answered": len(answers), "accepted": accepted, "refused_queue_full": refused,
                       "latency_median_s": latency[len(latency) // 2], "latency_max_s": latency[-1],
                       "wall_s": time.time() - t0}


@dataclass
class TruncatedFireRequest(IdlStruct, typename="droplet_rig_msgs::srv::dds_::Fire_Request_"):
    """A Fire request cut short: the Cyclone header's client_guid only."""
    client_guid: uint64


def malformed_request(domain, n=3):
    """Send n Fire requests too short to decode (on their own participant:
    one participant cannot hold two types for one topic). The rig must skip
    each with a message and keep serving."""
    sqos = Qos(Policy.Reliability.Reliable(0), Policy.Durability.Volatile, Policy.History.KeepLast(1024))
    dp = DomainParticipant(domain)
    w = DataWriter(dp, Topic(dp, "rq/rig/laser/fireRequest", TruncatedFireRequest, qos=sqos), qos=sqos)
    end = time.time() + 20
    while not w.get_matched_subscriptions():
        if time.time() > end:
            fail("the rig's request reader did not match within 20 s")
        time.sleep(0.05)
    for _ in range(n):
        w.write(TruncatedFireRequest(client_guid=0xBAD))
    time.sleep(1.0)  # let them arrive before this participant leaves
    print(json.dumps({"ok": True, "malformed_requests": n}))


def late_reader(dp, req, reply_topic, sqos, result, n=20, lateness_s=1.0):
    """The widest form of the discovery race: n requests go out before this
    client's reply reader exists. The rig must hold the replies until it has
    matched the reader (a reply written before is lost), and then answer all.
    The energy is out of range, so each is refused and no shot starts."""
    guid = 0x1A7E
    for k in range(n):
        req.write(FireRequest(client_guid=guid, seq=k, energy_j=5.0e-3))
    time.sleep(lateness_s)
    rep = DataReader(dp, reply_topic, qos=sqos)
    t0 = time.time()
    answers = {}
    while len(answers) < n and time.time() < t0 + 15:
        for s in rep.take(N=100):
            if s.client_guid == guid and not s.accepted and "energy_j" in s.message:
                answers.setdefault(s.seq, time.time() - t0)
        time.sleep(0.01)
    if len(answers) < n:
        fail("replies to requests sent before the reply reader existed were lost",
             answered=len(answers), missing_seqs=sorted(set(range(n)) - set(answers)))
    result["late_reader"] = {"requests": n, "answered": len(answers),
                             "last_reply_after_reader_s": max(answers.values())}


def double(x):
    """A DOUBLE ParameterValue."""
    return ParameterValue(type=3, bool_value=False, integer_value=0, double_value=x, string_value="",
                          byte_array_value=[], bool_array_value=[], integer_array_value=[],
                          double_array_value=[], string_array_value=[])


class ClockTypes:
    """The type names that endpoints on rt/clock announce (DDS built-in topics)."""

    def __init__(self, dp):
        self.dp = dp  # the readers live as long as their participant
        self.readers = [BuiltinDataReader(dp, BuiltinTopicDcpsPublication),
                        BuiltinDataReader(dp, BuiltinTopicDcpsSubscription)]
        self.seen = set()

    def look(self):
        for r in self.readers:
            for e in r.take(N=1000):
                if e.topic_name == "rt/clock":
                    self.seen.add(e.type_name)


def clock_types(domain, seconds):
    """Print the types announced on rt/clock within `seconds`."""
    clock = ClockTypes(DomainParticipant(domain))
    end = time.time() + seconds
    while time.time() < end:
        clock.look()
        time.sleep(0.05)
    print(json.dumps({"ok": True, "clock_types": sorted(clock.seen)}))


def parameters(domain, node):
    """Call `node`'s parameter services as an rmw_cyclonedds client would
    (list, describe, get, set in and out of range, get again), and collect
    the type names every participant announces on rt/clock."""
    sqos = Qos(Policy.Reliability.Reliable(0), Policy.Durability.Volatile, Policy.History.KeepLast(10))
    dp = DomainParticipant(domain)
    clock = ClockTypes(dp)
    see_clock, clock_types = clock.look, clock.seen

    services = {}
    for name, (req_t, rep_t) in [("list_parameters", LIST_PARAMETERS), ("describe_parameters", DESCRIBE_PARAMETERS),
                                 ("get_parameters", GET_PARAMETERS), ("set_parameters", SET_PARAMETERS)]:
        w = DataWriter(dp, Topic(dp, f"rq{node}/{name}Request", req_t, qos=sqos), qos=sqos)
        r = DataReader(dp, Topic(dp, f"rr{node}/{name}Reply", rep_t, qos=sqos), qos=sqos)
        services[name] = (req_t, w, r)
    end = time.time() + 20
    while not all(w.get_matched_subscriptions() and r.get_matched_publications() for _, w, r in services.values()):
        see_clock()
        if time.time() > end:
            fail("the parameter services did not match within 20 s", node=node,
                 clock_types=sorted(clock_types))
        time.sleep(0.05)
    guid, seq = 0x9A4A, [0]

    def call(name, **fields):
        req_t, w, r = services[name]
        seq[0] += 1
        k = seq[0]
        t0 = time.time()
        w.write(req_t(client_guid=guid, seq=k, **fields))
        rep = wait_for(r, lambda s: s.client_guid == guid and s.seq == k, 10)
        see_clock()
        if rep is None:
            fail(f"no reply to {name} in the Cyclone mapping within 10 s", node=node,
                 clock_types=sorted(clock_types))
        return rep, time.time() - t0

    listed, list_s = call("list_parameters", prefixes=[], depth=0)
    names = list(listed.result.names)
    if "wavelength_m" not in names or "polarization" not in names:
        fail("list_parameters lacks the laser's settings", names=names)
    described, _ = call("describe_parameters", names=["wavelength_m", "polarization"])
    w, pol = described.descriptors
    if not w.description or "not implemented" in w.description or len(w.floating_point_range) != 1:
        fail("wavelength_m is not described with a range", descriptor=str(w))
    got, _ = call("get_parameters", names=["wavelength_m"])
    before = got.values[0].double_value
    was_set, _ = call("set_parameters", parameters=[Parameter("wavelength_m", double(8.1e-7)),
                                                    Parameter("wavelength_m", double(1.064e-6))])
    ok, refused = was_set.results
    got, _ = call("get_parameters", names=["wavelength_m"])
    time.sleep(1.0)
    see_clock()
    r = w.floating_point_range[0]
    print(json.dumps({"ok": True, "node": node, "names": names, "list_reply_s": list_s,
                      "description": w.description, "range": [r.from_value, r.to_value],
                      "polarization_constraints": pol.additional_constraints, "polarization_type": pol.type,
                      "before": before, "in_range": [ok.successful, ok.reason],
                      "out_of_range": [refused.successful, refused.reason],
                      "after": got.values[0].double_value, "clock_types": sorted(clock_types)}))


def main():
    domain = int(os.environ.get("ROS_DOMAIN_ID", "0"))
    if len(sys.argv) > 1 and sys.argv[1] == "malformed_request":
        malformed_request(domain)
        return
    if len(sys.argv) > 2 and sys.argv[1] == "clock_types":
        clock_types(domain, float(sys.argv[2]))
        return
    if len(sys.argv) > 2 and sys.argv[1] == "parameters":
        parameters(domain, sys.argv[2])
        return
    qos = Qos(Policy.Reliability.Reliable(0), Policy.Durability.Volatile, Policy.History.KeepLast(10))
    dp = DomainParticipant(domain)
    trig = DataWriter(dp, Topic(dp, "rt/rig/laser/trigger", FireTrigger, qos=qos), qos=qos)
    pulses = DataReader(dp, Topic(dp, "rt/rig/laser/pulse", LaserPulse, qos=qos), qos=qos)
    shells = DataReader(dp, Topic(dp, "rt/rig/target/shells", ShellVelocities, qos=qos), qos=qos)
    images = DataReader(dp, Topic(dp, "rt/rig/camera/side/image_raw", Image, qos=qos), qos=qos)
    sqos = Qos(Policy.Reliability.Reliable(0), Policy.Durability.Volatile, Policy.History.KeepLast(1024))
    req = DataWriter(dp, Topic(dp, "rq/rig/laser/fireRequest", FireRequest, qos=sqos), qos=sqos)
    mode = sys.argv[1] if len(sys.argv) > 1 else "check"
    # "late_reader" opens its reply reader only after its requests are out.
    reply_topic = Topic(dp, "rr/rig/laser/fireReply", FireResponse, qos=sqos)
    rep = None if mode == "late_reader" else DataReader(dp, reply_topic, qos=sqos)
    # Wait until the rig's endpoints have matched ours (samples sent before are lost).
    end = time.time() + 20
    while time.time() < end:
        if trig.get_matched_subscriptions() and req.get_matched_subscriptions() and pulses.get_matched_publications() and (rep is None or rep.get_matched_publications()):
            break
        time.sleep(0.05)
    else:
        fail("rig endpoints did not match within 20 s")

    result = {}
    if mode == "late_reader":
        late_reader(dp, req, reply_topic, sqos, result)
        print(json.dumps({"ok": True, **result}))
        return
    if mode == "leave":
        # Trigger and vanish mid-shot: the rig must keep running.
        trig.write(FireTrigger(energy_j=1.2e-3))
        wait_for(pulses, lambda s: True, 30)
        print(json.dumps({"ok": True, "left": True}))
        os._exit(0)
    if mode == "scan":
        # A launch config with a sequencer: collect its per-setting statistics.
        topic = sys.argv[3] if len(sys.argv) > 3 else "rt/rig/sequencer/statistics"
        stats = DataReader(dp, Topic(dp, topic, SettingStatistics, qos=qos), qos=qos)
        got, pulse_ids = [], []
        end = time.time() + 90
        while len(got) < int(sys.argv[2]) and time.time() < end:
            got += [{"energy_j": s.energy_j, "delay_s": s.delay_s, "samples": s.samples,
                     "front_mean": s.front_transverse_mean_m_s, "front_std": s.front_transverse_std_m_s,
                     "rear_mean": s.rear_longitudinal_mean_m_s} for s in stats.take(N=10)]
            pulse_ids += [p.shot_id for p in pulses.take(N=100)]
            time.sleep(0.05)
        time.sleep(0.2)
        pulse_ids += [p.shot_id for p in pulses.take(N=100)]
        print(json.dumps({"ok": len(got) == int(sys.argv[2]), "statistics": got, "pulse_ids": pulse_ids}))
        return
    if mode == "burst":
        burst(req, rep, result)
        print(json.dumps({"ok": True, **result}))
        return
    # 1. Trigger by topic.
    trig.write(FireTrigger(energy_j=1.0e-3))
    p = wait_for(pulses, lambda s: True, 30)
    if p is None:
        fail("no LaserPulse after a topic trigger")
    expected_i = 4 * p.energy_j / (p.duration_s * math.pi * p.focal_diameter_m ** 2)
    if not (0.85e-3 < p.energy_j < 1.15e-3):
        fail("pulse energy not near the 1 mJ trigger", energy_j=p.energy_j)
    if abs(p.intensity_w_m2 - expected_i) > 1e-9 * expected_i or abs(p.duration_s - 800e-15) > 1e-18 or abs(p.focal_diameter_m - 60e-6) > 1e-12:
        fail("pulse fields inconsistent", pulse=str(p))
    sv = wait_for(shells, lambda s: s.shot_id == p.shot_id, 120)
    if sv is None:
        fail("no ShellVelocities for the topic-triggered shot")
    if not all(math.isfinite(v) for v in (sv.front_transverse_m_s, sv.rear_longitudinal_m_s)):
        fail("non-finite shell velocities")
    img = wait_for(images, lambda s: True, 30)
    if img is None:
        fail("no side-camera Image for the shot")
    data = bytes(img.data)
    dark = sum(1 for b in data if b == 0)
    if img.encoding != "mono8" or img.step != img.width or len(data) != img.width * img.height or not (0 < dark < len(data)):
        fail("bad Image", encoding=img.encoding, width=img.width, height=img.height, n=len(data), dark=dark)
    result["image"] = {"frame_id": img.header.frame_id, "width": img.width, "height": img.height, "dark_fraction": dark / len(data)}
    result["topic_shot"] = {"shot_id": p.shot_id, "energy_j": p.energy_j, "intensity_w_m2": p.intensity_w_m2,
                            "front_m_s": sv.front_transverse_m_s, "rear_m_s": sv.rear_longitudinal_m_s,
                            "polarization": p.polarization, "e_field_angle_rad": p.e_field_angle_rad,
                            "shells_e_field_angle_rad": sv.e_field_angle_rad,
                            "front_azimuthal_contrast": sv.front_azimuthal_contrast}
    # 2. Trigger by service (Cyclone mapping), then an out-of-range request.
    guid = 0x1234_5678
    req.write(FireRequest(client_guid=guid, seq=1, energy_j=0.8e-3))
    r = wait_for(rep, lambda s: s.client_guid == guid and s.seq == 1, 20)
    if r is None or not r.accepted:
        fail("service trigger not accepted", reply=str(r))
    p2 = wait_for(pulses, lambda s: s.shot_id == r.shot_id, 60)
    if p2 is None:
        fail("no LaserPulse for the service-triggered shot", shot_id=r.shot_id)
    req.write(FireRequest(client_guid=guid, seq=2, energy_j=5.0e-3))
    bad = wait_for(rep, lambda s: s.client_guid == guid and s.seq == 2, 20)
    if bad is None or bad.accepted or "energy_j" not in bad.message or "1.66e-3" not in bad.message:
        fail("out-of-range request not refused with the range", reply=str(bad))
    result["service_shot"] = {"shot_id": r.shot_id, "energy_j": p2.energy_j}
    # A topic trigger out of range is reported on the status topic.
    status = DataReader(dp, Topic(dp, "rt/rig/target/status", TargetStatus, qos=qos), qos=qos)
    time.sleep(0.5)
    trig.write(FireTrigger(energy_j=-1.0))
    ref = wait_for(status, lambda s: s.state == "refused", 20)
    if ref is None or "energy_j" not in ref.message:
        fail("out-of-range topic trigger not reported", status=str(ref))
    result["topic_refusal"] = ref.message
    result["refusal"] = bad.message
    # 3. What `ros2 node list` reads: ros_discovery_info (transient local).
    # Topic and type names are already proven: the samples above only
    # arrive when both match (rt/rig/laser/pulse, droplet_rig_msgs::msg::dds_::LaserPulse_, ...).
    # The topic is keyless, and each participant announces its nodes again
    # whenever one of them adds an endpoint (RustDDS sends a late reader every
    # announcement): keep them all, and read each participant's latest, as
    # ROS 2's graph cache does, until every wanted node is in one.
    tl = Qos(Policy.Reliability.Reliable(0), Policy.Durability.TransientLocal, Policy.History.KeepLast(1000))
    info = DataReader(dp, Topic(dp, "ros_discovery_info", ParticipantEntitiesInfo, qos=tl), qos=tl)
    want = {("/rig", "laser"), ("/rig", "droplet_generator"), ("/rig", "target"), ("/rig", "clock"), ("/rig", "cameras")}
    latest, names = {}, set()
    end = time.time() + 10
    while time.time() < end and not want <= names:
        for s in info.take(N=200):
            latest[bytes(s.gid.data)] = [(n.node_namespace, n.node_name, len(n.writer_gid_seq))
                                         for n in s.node_entities_info_seq]
        names = {(ns, n) for nodes in latest.values() for ns, n, _ in nodes}
        time.sleep(0.05)
    if not want <= names:
        fail("nodes not seen in ros_discovery_info", seen=sorted(names))
    result["nodes"] = sorted(n for nodes in latest.values() for n in nodes)
    # The laser's settings are ROS 2 parameters: its get_parameters service answers on this topic.
    params = DataReader(dp, Topic(dp, "rr/rig/laser/get_parametersReply", GetParametersResponse, qos=sqos), qos=sqos)
    end = time.time() + 10
    while time.time() < end and not params.get_matched_publications():
        time.sleep(0.05)
    if not params.get_matched_publications():
        fail("no /rig/laser/get_parameters service")
    result["parameter_service"] = "rr/rig/laser/get_parametersReply"
    result["topics_matched"] = ["rt/rig/laser/trigger", "rt/rig/laser/pulse", "rt/rig/target/shells",
                                "rq/rig/laser/fireRequest", "rr/rig/laser/fireReply"]
    time.sleep(0.5)  # linger so the last acks complete (see docs/ros2.md)
    print(json.dumps({"ok": True, **result}))


if __name__ == "__main__":
    main()
