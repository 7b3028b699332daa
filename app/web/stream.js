// The streamed pose frames and their interpolation: plain data, no three.js,
// so node can test it (tests/browser/stream_test.mjs).
//
// A frame (GET /api/stream, event "frame"; docs/viewer.md) holds the
// simulated time t, the speed, whether the run is paused, and per agent the
// root and Hips positions (metres), the heading (radians), every joint's
// local rotation as quaternions [x, y, z, w] in joint order, the eye position,
// the gaze direction, the gaze target and the running tasks.

// How far behind the newest frame playback runs, in wall seconds: over two
// frames at 30 a second (the server sends 40), so there is nearly always a
// frame on each side of the time drawn.
export const PLAYBACK_DELAY_S = 0.08;
// Frames kept, oldest dropped first (1.5 seconds at 40 a second).
export const MAX_FRAMES = 60;

export function lerp(a, b, u) {
  return a + (b - a) * u;
}

export function lerp3(a, b, u) {
  return [lerp(a[0], b[0], u), lerp(a[1], b[1], u), lerp(a[2], b[2], u)];
}

// Normalised linear interpolation of quaternions packed 4 by 4 in flat
// arrays, taking the shorter way round (q and -q are the same rotation).
export function nlerpQuats(a, b, u) {
  const out = new Array(a.length);
  for (let i = 0; i + 3 < a.length; i += 4) {
    const s = a[i] * b[i] + a[i + 1] * b[i + 1] + a[i + 2] * b[i + 2] + a[i + 3] * b[i + 3] < 0 ? -1 : 1;
    let n = 0;
    for (let k = 0; k < 4; ++k) {
      out[i + k] = lerp(a[i + k], s * b[i + k], u);
      n += out[i + k] * out[i + k];
    }
    n = Math.sqrt(n) || 1;
    for (let k = 0; k < 4; ++k) out[i + k] /= n;
  }
  return out;
}

// One agent between two frames; what does not interpolate (names, tasks,
// target) comes from the nearer one.
export function blendAgent(a, b, u) {
  const near = u < 0.5 ? a : b;
  return {
    name: a.name,
    root: lerp3(a.root, b.root, u),
    hips: lerp3(a.hips, b.hips, u),
    heading: near.heading,
    pose: a.pose.length === b.pose.length ? nlerpQuats(a.pose, b.pose, u) : near.pose,
    eye: lerp3(a.eye, b.eye, u),
    gaze: lerp3(a.gaze, b.gaze, u),
    target: near.target,
    tasks: near.tasks,
  };
}

export class PoseBuffer {
  constructor() {
    this.frames = [];  // {frame, wall}: wall is when it arrived, in ms
  }

  // nowMs: a monotonic clock in milliseconds (performance.now()).
  push(frame, nowMs) {
    const last = this.frames[this.frames.length - 1];
    // A frame from before the newest (a reconnect to a restarted run)
    // starts the buffer again.
    if (last && frame.t < last.frame.t) this.frames = [];
    if (last && frame.t === last.frame.t) this.frames[this.frames.length - 1] = {frame, wall: nowMs};
    else this.frames.push({frame, wall: nowMs});
    if (this.frames.length > MAX_FRAMES) this.frames.splice(0, this.frames.length - MAX_FRAMES);
  }

  latest() {
    return this.frames.length ? this.frames[this.frames.length - 1].frame : null;
  }

  // The simulated time to draw at nowMs: the newest frame's, moved on by the
  // wall time since it came at its speed, less the playback delay; within the
  // frames held.
  playbackTime(nowMs) {
    const n = this.frames.length;
    if (n === 0) return 0;
    const last = this.frames[n - 1];
    const speed = last.frame.paused ? 0 : last.frame.speed;
    const t = last.frame.t + ((nowMs - last.wall) / 1000 - PLAYBACK_DELAY_S) * speed;
    return Math.min(Math.max(t, this.frames[0].frame.t), last.frame.t);
  }

  // {t, agents: [...], objects} at nowMs, or null before the first frame.
  sample(nowMs) {
    const n = this.frames.length;
    if (n === 0) return null;
    const t = this.playbackTime(nowMs);
    let i = n - 1;
    while (i > 0 && this.frames[i - 1].frame.t > t) --i;
    const b = this.frames[i].frame;
    const a = i > 0 ? this.frames[i - 1].frame : b;
    const u = b.t > a.t ? Math.min(Math.max((t - a.t) / (b.t - a.t), 0), 1) : 1;
    const agents = b.agents.map((ab) => {
      const aa = a.agents.find((x) => x.name === ab.name);
      return aa ? blendAgent(aa, ab, u) : ab;
    });
    const objects = b.objects.map((ob) => {
      const oa = a.objects.find((x) => x.name === ob.name);
      if (!oa || oa.gone || ob.gone) return u < 0.5 && oa ? oa : ob;
      return {name: ob.name, position: lerp3(oa.position, ob.position, u), yaw: (u < 0.5 ? oa : ob).yaw};
    });
    return {t, agents, objects, paused: b.paused, speed: b.speed};
  }
}
