// Kestrel's MAVLink codec against node-mavlink, an independent implementation (npm package
// node-mavlink, its message classes generated from the same XML). Driven by mavlink_interop_test:
//   node interop.cjs magic ID...        one JSON line per id: node-mavlink's CRC_EXTRA and length
//   node interop.cjs decode FILE KEYHEX frames written by Kestrel, decoded here, one JSON line each
//   node interop.cjs encode FILE KEYHEX frames written here for Kestrel to decode
'use strict';
const fs = require('fs');
const nm = require('node-mavlink');

const REGISTRY = {...nm.minimal.REGISTRY, ...nm.common.REGISTRY};

// JSON has no 64-bit integers: BigInt values become decimal strings.
function plain(v) {
    if (typeof v === 'bigint') return v.toString();
    if (Array.isArray(v)) return v.map(plain);
    if (v && typeof v === 'object') {
        const o = {};
        for (const k of Object.keys(v)) o[k] = plain(v[k]);
        return o;
    }
    return v;
}

const [mode, ...args] = process.argv.slice(2);
if (mode === 'magic') {
    for (const id of args) {
        const c = REGISTRY[Number(id)];
        console.log(JSON.stringify(c ? {id: Number(id), name: c.MSG_NAME, magic: c.MAGIC_NUMBER,
                                         length: c.PAYLOAD_LENGTH}
                                     : {id: Number(id), missing: true}));
    }
} else if (mode === 'decode') {
    const key = Buffer.from(args[1], 'hex');
    let crcErrors = 0;
    const reader = fs.createReadStream(args[0])
                       .pipe(new nm.MavLinkPacketSplitter({}, {onCrcError: () => crcErrors++}))
                       .pipe(new nm.MavLinkPacketParser());
    reader.on('data', packet => {
        const clazz = REGISTRY[packet.header.msgid];
        const h = packet.header;
        console.log(JSON.stringify({
            msgid: h.msgid, seq: h.seq, sysid: h.sysid, compid: h.compid,
            signed: !!packet.signature,
            signatureOk: packet.signature ? packet.signature.matches(key) : null,
            fields: clazz ? plain(packet.protocol.data(packet.payload, clazz)) : null,
        }));
    });
    reader.on('end', () => console.log(JSON.stringify({crcErrors})));
} else if (mode === 'encode') {
    const key = Buffer.from(args[1], 'hex');
    const out = [];
    const proto = new nm.MavLinkProtocolV2(7, 191);
    const hb = new nm.minimal.Heartbeat();
    hb.type = 18;
    hb.autopilot = 8;
    hb.baseMode = 0;
    hb.customMode = 123456;
    hb.systemStatus = 4;
    hb.mavlinkVersion = 3;
    out.push(proto.serialize(hb, 0));
    const sat = new nm.common.SetAttitudeTarget();
    sat.timeBootMs = 4242;
    sat.targetSystem = 1;
    sat.targetComponent = 1;
    sat.typeMask = 7;
    sat.q = [1, 0, 0, 0];
    sat.bodyRollRate = 0;
    sat.bodyPitchRate = 0;
    sat.bodyYawRate = 0;
    sat.thrust = 0.625;
    sat.thrustBody = [0, 0, 0];
    out.push(proto.serialize(sat, 1));
    const cmd = new nm.common.CommandLong();
    cmd.targetSystem = 1;
    cmd.targetComponent = 1;
    cmd.command = 400;
    cmd.confirmation = 0;
    cmd._param1 = 1;
    cmd._param2 = 0;
    cmd._param3 = 0;
    cmd._param4 = 0;
    cmd._param5 = 0;
    cmd._param6 = 0;
    cmd._param7 = 0;
    out.push(proto.serialize(cmd, 2));
    const st = new nm.common.StatusText();
    st.severity = 6;
    st.text = 'interop from node-mavlink';
    st.id = 0;
    st.chunkSeq = 0;
    out.push(proto.serialize(st, 3));
    // Signed: the incompat flag is set before the checksum, as MAVLink 2 requires.
    const signedProto = new nm.MavLinkProtocolV2(7, 191, 0x01);
    const att = new nm.common.Attitude();
    att.timeBootMs = 99;
    att.roll = 0.25;
    att.pitch = -0.5;
    att.yaw = 1.5;
    att.rollspeed = 0;
    att.pitchspeed = 0;
    att.yawspeed = 0;
    out.push(signedProto.sign(signedProto.serialize(att, 4), 2, key, Date.UTC(2026, 0, 1)));
    fs.writeFileSync(args[0], Buffer.concat(out));
} else {
    console.error('usage: interop.cjs magic ID... | decode FILE KEYHEX | encode FILE KEYHEX');
    process.exit(2);
}
