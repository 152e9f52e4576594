// A lesson step's prediction, asked before Do it: a group of choices (radio buttons) or a
// number box, built from the step's `predict` ({ ask, choices } or { ask, number: { min, max,
// unit } }). `read()` gives what the class predicted, or a one-line problem (a number out of
// range, not a number); nothing here throws.

const $ = (id) => document.getElementById(id);

/** What the class predicted: { text } (shown back), { none: true } or { error } (one line). */
export function readPrediction(predict) {
  if (!predict) return { none: true };
  if (predict.choices) {
    const picked = document.querySelector('#lesson-predict input[name="lesson-choice"]:checked');
    return picked ? { text: `“${predict.choices[Number(picked.value)]}”` } : { none: true };
  }
  const raw = $('lesson-predict-number').value.trim();
  if (raw === '') return { none: true };
  const { min, max, unit } = predict.number;
  const v = /^[+-]?(\d+([.,]\d*)?|[.,]\d+)$/.test(raw) ? Number(raw.replace(',', '.')) : NaN;
  if (!Number.isFinite(v)) return { error: `Your prediction "${raw.slice(0, 20)}" is not a number: type a number from ${min} to ${max}${unit ? ` (${unit})` : ''}, or leave it empty.` };
  if (v < min || v > max) return { error: `Your prediction ${v} is out of range: type a number from ${min} to ${max}${unit ? ` (${unit})` : ''}, or leave it empty.` };
  return { text: `${v}${unit ? `${unit === '%' ? '' : ' '}${unit}` : ''}` };
}

/** Show the step's prediction form (empty), or hide it for a step without one. */
export function showPrediction(predict) {
  const box = $('lesson-predict');
  box.hidden = !predict;
  $('lesson-predict-error').hidden = true;
  if (!predict) return;
  $('lesson-predict-ask').textContent = predict.ask;
  const choices = $('lesson-predict-choices');
  const number = $('lesson-predict-number-field');
  choices.hidden = !predict.choices;
  number.hidden = Boolean(predict.choices);
  if (predict.choices) {
    choices.replaceChildren(...predict.choices.map((text, i) => {
      const label = document.createElement('label');
      label.className = 'lesson-choice';
      const input = Object.assign(document.createElement('input'), { type: 'radio', name: 'lesson-choice', value: String(i) });
      label.append(input, ` ${text}`);
      return label;
    }));
  } else {
    const { min, max, unit } = predict.number;
    $('lesson-predict-number').value = '';
    $('lesson-predict-unit').textContent = unit ?? '';
    $('lesson-predict-range').textContent = `a number from ${min} to ${max}; leave it empty to skip`;
  }
}

/** Say a prediction's problem under the form (or clear it, with null). */
export function predictionProblem(message) {
  $('lesson-predict-error').textContent = message ?? '';
  $('lesson-predict-error').hidden = !message;
}
