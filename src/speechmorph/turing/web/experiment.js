// Visual Turing test (Ezzat 2002, chapter 10), run with jsPsych.
// URL: index.html?paradigm=single|fast|double&subject=<n>. The trial list comes from
// trials/<paradigm>_<subject>.json (clip names only; the answer key is not in this folder).
// At the end the responses are POSTed as CSV to /save (server.py writes <paradigm>_<subject>.csv in its answers
// folder, outside this one).
const INSTRUCTIONS = {
  single: "You will see short videos of a talker, one at a time. After each video press R if you think it is a real recording, S if you think it is synthetic.",
  fast: "You will see short videos of a talker, one after another without pauses. While each video plays press R (real) or S (synthetic) as fast as you can.",
  double: "You will see pairs of videos of the same sentence: one is real, one is synthetic. After the second video press 1 if the first was real, 2 if the second was real."
};

function params() {
  const q = new URLSearchParams(window.location.search);
  const paradigm = q.get("paradigm") || "single";
  const subject = q.get("subject") || "0";
  if (!(paradigm in INSTRUCTIONS) || !/^[0-9]{1,12}$/.test(subject)) {
    throw new Error("bad paradigm or subject in the URL: " + window.location.search);
  }
  return {paradigm, subject};
}

function timeline(paradigm, subject, trials) {
  const out = [];
  trials.forEach((t, i) => {
    const data = {paradigm, subject, trial: i, stimuli: t.stimuli.join("|"), task: "response"};
    const clips = t.stimuli.map((s) => "stimuli/" + s);
    if (paradigm === "double") {
      out.push({type: jsPsychVideoKeyboardResponse, stimulus: [clips[0]], choices: "NO_KEYS",
                trial_ends_after_video: true, data: {paradigm, subject, trial: i, task: "view"}});
      out.push({type: jsPsychVideoKeyboardResponse, stimulus: [clips[1]], choices: ["1", "2"],
                prompt: "<p>Which was real? 1 = first, 2 = second</p>", response_allowed_while_playing: false,
                trial_ends_after_video: false, post_trial_gap: 500, data});
    } else if (paradigm === "fast") {
      out.push({type: jsPsychVideoKeyboardResponse, stimulus: clips, choices: ["r", "s"],
                prompt: "<p>R = real, S = synthetic</p>", response_allowed_while_playing: true,
                trial_ends_after_video: true, response_ends_trial: true, post_trial_gap: 0, data});
    } else {
      out.push({type: jsPsychVideoKeyboardResponse, stimulus: clips, choices: ["r", "s"],
                prompt: "<p>R = real, S = synthetic</p>", response_allowed_while_playing: false,
                trial_ends_after_video: false, post_trial_gap: 500, data});
    }
  });
  return out;
}

async function start() {
  const {paradigm, subject} = params();
  const trials = await (await fetch(`trials/${paradigm}_${subject}.json`)).json();
  document.getElementById("intro").remove();
  const jsPsych = initJsPsych({
    on_finish: async () => {
      const csv = jsPsych.data.get().filter({task: "response"}).csv();
      const reply = await fetch(`save?paradigm=${paradigm}&subject=${subject}`, {method: "POST", body: csv});
      document.body.innerHTML = reply.ok ? '<p id="done">Thank you: your answers are saved.</p>'
                                         : '<p id="failed">Saving the answers failed: tell the experimenter.</p>';
    }
  });
  jsPsych.run(timeline(paradigm, subject, trials));
}

window.addEventListener("DOMContentLoaded", () => {
  const {paradigm} = params();
  document.getElementById("instructions").textContent = INSTRUCTIONS[paradigm];
  document.getElementById("start").addEventListener("click", start);
});
