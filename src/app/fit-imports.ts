// File ▸ "Fit imported models to 2 units" (issue 15 §1): whether an import sets the model's scale
// from its bounding box, so a model arrives at a size that fits the view whatever its units, or
// keeps the model's own size (scale 1). A preference of the user (kept in localStorage, on unless
// turned off), not part of the file.
const KEY = 'inbetween.fitImports';

export function loadFitImports(): boolean {
  try {
    return localStorage.getItem(KEY) !== 'off';
  } catch {
    return true; // storage switched off: the default, every time
  }
}

export function saveFitImports(on: boolean): void {
  try {
    localStorage.setItem(KEY, on ? 'on' : 'off');
  } catch {
    // storage switched off: the choice lasts for this page only
  }
}
