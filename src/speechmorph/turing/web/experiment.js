// The experiments of Ezzat (2002), chapter 10, run with jsPsych: three visual Turing tests (single,
// fast, double) and the intelligibility test (lipreading of silent clips).
//
// URL: index.html?paradigm=single|fast|double|lipreading[&subject=<n>]
//      [&PROLIFIC_PID=...&STUDY_ID=...&SESSION_ID=...]   (Prolific's URL parameters, recorded)
// Without subject, the trial list is chosen from PROLIFIC_PID (a hash), else from JATOS's study
// result id, else list 0. The pages: information and consent, a media check, instructions,
// practice trials, the trials with attention checks, a completion page with the completion code
// (and the redirect of config.json's completion_url). The texts come from config.json.
//
// Answers: POSTed as CSV to /save (server.py writes <paradigm>_<subject>.csv in its answers folder,
// outside this one); or, when the page runs in JATOS (window.jatos), sent by
// jatos.submitResultData and the study ended by jatos.endStudy.
"use strict";

const PARADIGMS = ["single", "fast", "double", "lipreading"];
const SAVED_TASKS = ["consent", "media_check", "practice", "response", "attention"];

function fnv1a(text) {
  let h = 0x811c9dc5;
  for (const c of text) { h ^= c.codePointAt(0); h = Math.imul(h, 0x01000193) >>> 0; }
  return h;
}

// The run's settings from the URL query (or JATOS's copy of it): paradigm, subject (trial list),
// participant, study and session (Prolific's ids, or empty).
function settingsFrom(query, config) {
  const get = (k) => (query[k] === undefined || query[k] === null ? "" : String(query[k]));
  const paradigm = get("paradigm") || "single";
  const participant = get("PROLIFIC_PID");
  let subject = get("subject");
  if (!subject && participant) subject = String(fnv1a(participant) % config.subjects);
  if (!subject && window.jatos && jatos.studyResultId) subject = String(Number(jatos.studyResultId) % config.subjects);
  if (!subject) subject = "0";
  if (!PARADIGMS.includes(paradigm) || !/^[0-9]{1,12}$/.test(subject) || Number(subject) >= config.subjects) {
    throw new Error(`bad paradigm or subject in the URL (paradigm ${paradigm}, subject ${subject}; ` +
                    `${config.subjects} trial lists)`);
  }
  if (!/^[A-Za-z0-9_-]{0,64}$/.test(participant + get("STUDY_ID") + get("SESSION_ID"))) {
    throw new Error("bad PROLIFIC_PID, STUDY_ID or SESSION_ID in the URL");
  }
  return {paradigm, subject, participant, study: get("STUDY_ID"), session: get("SESSION_ID")};
}

function page(html) { return `<div class="page">${html}</div>`; }

function consentTrial(config) {
  return {type: jsPsychSurveyHtmlForm, button_label: "Continue", data: {task: "consent"},
          html: page(`<h1>${config.title}</h1>${config.information}
                 <p><label><input type="checkbox" id="consent" name="consent" value="yes" required> ${config.consent}</label></p>`)};
}

// The media check: a clip (with sound, or silent for lipreading) and a question whose answer needs
// it to have played; repeated until answered right.
function mediaCheck(config, paradigm) {
  const check = config.media_check;
  const silent = paradigm === "lipreading";
  const choices = silent ? ["Yes, I saw the talker speak", "No, the video did not play"] : check.choices;
  const expected = silent ? 0 : choices.indexOf(check.answer);
  const question = silent ? "<p>Did the video play? The videos of this study have no sound.</p>"
                          : "<p>Which word did the talker say last? If you heard nothing, turn the sound on and press any word: the clip plays again.</p>";
  return {
    timeline: [
      {type: jsPsychVideoKeyboardResponse, stimulus: ["stimuli/" + (silent ? check.silent_clip : check.clip)],
       choices: "NO_KEYS", trial_ends_after_video: true, prompt: "<p>A test of your video" + (silent ? "" : " and sound") + "</p>",
       data: {task: "media_check_view"}},
      {type: jsPsychHtmlButtonResponse, stimulus: question, choices,
       data: {task: "media_check", expected: String(expected)},
       on_finish: (d) => { d.correct = String(d.response) === String(expected); }},
    ],
    loop_function: (data) => !data.filter({task: "media_check"}).values()[0].correct,
  };
}

function lipreadingForm(config) {
  const lr = config.lipreading;
  if (lr.format === "grid") {
    const slot = (name, words) => `<label>${name}<select name="${name}" required><option value="">—</option>` +
      words.map((w) => `<option value="${w}">${w}</option>`).join("") + "</select></label>";
    return "<p>Which words did the talker say? Choose one in each box (guess if unsure).</p><div class=\"slots\">" +
      Object.entries(lr.slots).map(([n, w]) => slot(n, w)).join("") + "</div>";
  }
  return '<p>Type the words the talker said (guess if unsure).</p><p><input type="text" name="words" size="40" required autocomplete="off"></p>';
}

// The jsPsych trials of one item of a trial list (a clip or pair, or an attention check).
function trialsOf(item, i, task, paradigm, config) {
  const data = {task, trial: i};
  if (item.attention) {
    return [{type: jsPsychHtmlKeyboardResponse, choices: "ALL_KEYS", post_trial_gap: 300,
             stimulus: page(`<p>Attention check: press the <b>${item.attention.toUpperCase()}</b> key now.</p>`),
             data: {...data, task: "attention", expected: item.attention}}];
  }
  const clips = item.stimuli.map((s) => "stimuli/" + s);
  data.stimuli = item.stimuli.join("|");
  if (paradigm === "lipreading") {
    return [{type: jsPsychVideoKeyboardResponse, stimulus: [clips[0]], choices: "NO_KEYS", trial_ends_after_video: true,
             data: {task: task + "_view", trial: i}},
            {type: jsPsychSurveyHtmlForm, html: lipreadingForm(config), button_label: "Next", data}];
  }
  if (paradigm === "double") {
    return [{type: jsPsychVideoKeyboardResponse, stimulus: [clips[0]], choices: "NO_KEYS",
             trial_ends_after_video: true, data: {task: task + "_view", trial: i}},
            {type: jsPsychVideoKeyboardResponse, stimulus: [clips[1]], choices: ["1", "2"],
             prompt: "<p>Which was real? 1 = first, 2 = second</p>", response_allowed_while_playing: false,
             trial_ends_after_video: false, post_trial_gap: 500, data}];
  }
  const fast = paradigm === "fast";
  return [{type: jsPsychVideoKeyboardResponse, stimulus: clips, choices: ["r", "s"],
           prompt: "<p>R = real, S = synthetic</p>", response_allowed_while_playing: fast,
           trial_ends_after_video: fast, response_ends_trial: true, post_trial_gap: fast ? 0 : 500, data}];
}

function button(html, label) {
  return {type: jsPsychHtmlButtonResponse, stimulus: page(html), choices: [label], data: {task: "page"}};
}

// Save the answers; returns whether they were saved.
async function save(csv, run) {
  if (window.jatos) {
    try { await jatos.submitResultData(csv); return true; } catch (err) { return false; }
  }
  const reply = await fetch(`save?paradigm=${run.paradigm}&subject=${run.subject}`, {method: "POST", body: csv});
  return reply.ok;
}

function finish(saved, config) {
  const code = config.completion_code ? `<p>Your completion code: <b id="code">${config.completion_code}</b></p>` : "";
  const link = config.completion_url ? `<p><a id="continue" href="${config.completion_url}">Continue</a> (you will be taken there in a few seconds)</p>` : "";
  document.body.innerHTML = saved ? page(`<div id="done"><p>Thank you: your answers are saved.</p>${code}${link}</div>`)
                                  : page('<p id="failed">Saving the answers failed: please tell the experimenter.</p>');
  if (!saved) return;
  if (window.jatos) {
    if (config.completion_url) jatos.endStudyAndRedirect(config.completion_url, true, "completed");
    else jatos.endStudy(true, "completed", false);
  } else if (config.completion_url) {
    setTimeout(() => window.location.assign(config.completion_url), 5000);
  }
}

async function run(query) {
  const config = await (await fetch("config.json")).json();
  let settings;
  try { settings = settingsFrom(query, config); } catch (err) {
    document.body.innerHTML = page(`<p id="failed">${err.message}</p>`);
    throw err;
  }
  const {paradigm, subject} = settings;
  const trials = await (await fetch(`trials/${paradigm}_${subject}.json`)).json();
  const practice = await (await fetch(`trials/practice_${paradigm}.json`)).json();
  const jsPsych = initJsPsych({
    on_finish: async () => {
      const csv = jsPsych.data.get().filterCustom((t) => SAVED_TASKS.includes(t.task)).csv();
      finish(await save(csv, settings), config);
    },
  });
  jsPsych.data.addProperties(settings);
  const timeline = [consentTrial(config), mediaCheck(config, paradigm)];
  timeline.push(button(`<p>${config.instructions[paradigm]}</p>`, practice.length ? "Start the practice" : "Start"));
  if (practice.length) {
    practice.forEach((item, i) => timeline.push(...trialsOf(item, i, "practice", paradigm, config)));
    timeline.push(button("<p>That was the practice. The study starts now.</p>", "Start"));
  }
  trials.forEach((item, i) => timeline.push(...trialsOf(item, i, "response", paradigm, config)));
  jsPsych.run(timeline);
}

if (window.jatos) {
  jatos.onLoad(() => run(jatos.urlQueryParameters || {}));
} else {
  window.addEventListener("DOMContentLoaded", () => run(Object.fromEntries(new URLSearchParams(window.location.search))));
}
