// A finished run played back (vhuman serve --replay OUT/): what the page
// reads from its trace.json (docs/trace-format.md), as plain data, so node
// can test it (tests/browser/stream_test.mjs).

// The last frame at or before t (frames are in time order), or the first.
export function frameAt(frames, t) {
  let lo = 0, hi = frames.length - 1;
  if (hi < 0) return null;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (frames[mid].t <= t) lo = mid;
    else hi = mid - 1;
  }
  return frames[lo];
}

const plain = (s) => String(s).replaceAll('_', ' ');
const the = (name) => (name ? 'the ' + plain(name) : 'a point');

// A trace event as a log line {kind, t, agent, text}, or null for those a
// person need not read (the PARs an instruction was read as, captures).
export function describeEvent(e, agents) {
  const who = (name) => (agents.includes(name) ? name : the(name));
  const line = (kind, text) => ({kind, t: e.t, agent: e.agent, text});
  switch (e.type) {
    case 'instruction': return line('instruction', e.text);
    case 'say': return line('narration', `"${e.text}"`);
    case 'world': return line('narration', e.text);
    case 'task': {
      // The trace names the task and its object; the narrator's phrasing
      // ("walk to the table") is the terminal's, so this stays literal.
      if (e.status === 'queued') return null;
      const what = plain(e.task) + (e.object ? ` (${who(e.object)})` : '');
      return line('narration', `${e.status}: ${what}` + (e.reason ? `: ${e.reason}` : ''));
    }
    case 'gaze_shift':
      return line('narration', `looks at ${e.target ? who(e.target) : 'a point'} (${e.level} ${e.behavior}, ` +
                  `${Math.round(e.amplitude_deg)} deg)`);
    case 'par':
    case 'capture': return null;
    default: return line('narration', e.type + (e.text ? ': ' + e.text : ''));
  }
}

// Where the gaze shifts are on a timeline of the run, as fractions of its
// duration, with their level (deliberate, exogenous, idle).
export function gazeMarks(events, duration) {
  return events.filter((e) => e.type === 'gaze_shift')
      .map((e) => ({at: duration > 0 ? Math.min(e.t / duration, 1) : 0, level: e.level, agent: e.agent, t: e.t}));
}
