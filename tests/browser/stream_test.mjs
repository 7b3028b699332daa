// The page's pure modules without a browser (node --test): the interpolation
// (app/web/stream.js) and the replay's reading of a trace (app/web/replay.js).
import {test} from 'node:test';
import assert from 'node:assert/strict';
import {PoseBuffer, nlerpQuats, PLAYBACK_DELAY_S, MAX_FRAMES} from '../../app/web/stream.js';
import {frameAt, describeEvent, gazeMarks} from '../../app/web/replay.js';

const agent = (x, q = [0, 0, 0, 1]) => ({
  name: 'ava', root: [x, 0, 0], hips: [x, 0.9, 0], heading: 0, pose: q, eye: [x, 1.6, 0], gaze: [0, 0, 1],
  target: '', tasks: x > 0.5 ? ['walk'] : [],
});
const frame = (t, x, extra = {}) => ({t, speed: 1, paused: false, agents: [agent(x)], objects: [], ...extra});

test('between two frames, positions are interpolated', () => {
  const b = new PoseBuffer();
  b.push(frame(0, 0), 0);
  b.push(frame(1 / 30, 1), 1000 / 30);
  // Drawn PLAYBACK_DELAY_S behind the newest frame's time, as wall time passes.
  const now = 1000 / 30 + (PLAYBACK_DELAY_S - 1 / 60) * 1000;
  const s = b.sample(now);
  assert.ok(Math.abs(s.t - 1 / 60) < 1e-9);
  assert.ok(Math.abs(s.agents[0].root[0] - 0.5) < 1e-9);
});

test('playback stays within the frames held', () => {
  const b = new PoseBuffer();
  b.push(frame(2, 0), 0);
  b.push(frame(2.5, 1), 10);
  assert.equal(b.sample(-1e6).t, 2);
  assert.equal(b.sample(1e6).t, 2.5);
  assert.equal(b.sample(1e6).agents[0].root[0], 1);
});

test('paused, playback holds at the newest frame', () => {
  const b = new PoseBuffer();
  b.push(frame(1, 0), 0);
  b.push(frame(2, 1, {paused: true}), 0);
  assert.equal(b.sample(5000).t, 2);
});

test('a frame older than the newest starts the buffer again', () => {
  const b = new PoseBuffer();
  b.push(frame(5, 0), 0);
  b.push(frame(1, 1), 10);
  assert.equal(b.frames.length, 1);
  assert.equal(b.latest().t, 1);
});

test('the buffer is bounded', () => {
  const b = new PoseBuffer();
  for (let i = 0; i < MAX_FRAMES + 20; ++i) b.push(frame(i / 30, 0), i);
  assert.equal(b.frames.length, MAX_FRAMES);
});

test('quaternions take the short way and stay unit length', () => {
  const s = Math.SQRT1_2;
  const q = nlerpQuats([0, 0, 0, 1], [0, 0, 0, -1], 0.5);  // the same rotation, opposite signs
  assert.deepEqual(q.map((v) => Math.abs(v)), [0, 0, 0, 1]);
  const h = nlerpQuats([0, 0, 0, 1], [0, s, 0, s], 0.5);
  assert.ok(Math.abs(Math.hypot(...h) - 1) < 1e-12);
  assert.ok(h[1] > 0 && h[3] > h[1]);
});

test('frameAt finds the last frame at or before a time', () => {
  const frames = [{t: 0}, {t: 0.5}, {t: 1}];
  assert.equal(frameAt(frames, -1).t, 0);
  assert.equal(frameAt(frames, 0.7).t, 0.5);
  assert.equal(frameAt(frames, 1).t, 1);
  assert.equal(frameAt(frames, 9).t, 1);
  assert.equal(frameAt([], 1), null);
});

test('trace events become log lines; PARs and captures do not', () => {
  const agents = ['ava', 'ben'];
  assert.equal(describeEvent({t: 1, agent: 'ava', type: 'task', task: 'pick_up', object: 'red_cup', status: 'done'}, agents).text,
               'done: pick up (the red cup)');
  assert.equal(describeEvent({t: 1, agent: 'ava', type: 'gaze_shift', target: 'ben', level: 'exogenous',
                              behavior: 'peripheral', amplitude_deg: 31.6}, agents).text,
               'looks at ben (exogenous peripheral, 32 deg)');
  assert.equal(describeEvent({t: 1, agent: 'ava', type: 'say', text: 'Which cup?'}, agents).text, '"Which cup?"');
  assert.equal(describeEvent({t: 1, agent: 'ava', type: 'par'}, agents), null);
  assert.equal(describeEvent({t: 1, agent: 'ava', type: 'capture'}, agents), null);
});

test('gaze shifts are marked on the timeline', () => {
  const marks = gazeMarks([{type: 'gaze_shift', t: 1, level: 'idle', agent: 'ava'}, {type: 'say', t: 2}], 4);
  assert.deepEqual(marks, [{at: 0.25, level: 'idle', agent: 'ava', t: 1}]);
});
