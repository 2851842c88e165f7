// The panel's short help: a collapsed `<details>` whose text (helpText.ts) is loaded when it is first opened,
// so the initial bundle does not carry it.

/** A collapsed `<details>` "About the curves". */
export function createHelp(): HTMLDetailsElement {
  const details = document.createElement('details');
  details.className = 'pl-help';
  const summary = document.createElement('summary');
  summary.textContent = 'About the curves';
  details.append(summary);
  let loading = false;
  details.addEventListener('toggle', () => {
    if (!details.open || loading) return;
    loading = true;
    void import('./helpText').then(({ helpParagraphs }) => {
      details.append(...helpParagraphs());
    });
  });
  return details;
}
