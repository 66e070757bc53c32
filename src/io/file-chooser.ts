// The browser's file chooser, through an <input type=file> that is never put in the page (it works
// in every browser and in the browser tests' file chooser; showOpenFilePicker does not).
//
// Chrome collects a detached <input> that nothing refers to, even while its chooser is up: the
// files the user then picks never arrive (no change event), and a browser test gets no chooser at
// all (Playwright finds the input gone and says nothing). The input is held here until it reports.

let choosing: HTMLInputElement | undefined;

/** Asks for files: the files picked, or undefined when the user cancels. */
export function chooseFiles(accept: string, options: { multiple?: boolean; label?: string } = {}): Promise<File[] | undefined> {
  return new Promise((resolve) => {
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = accept;
    input.multiple = options.multiple ?? false;
    if (options.label) input.setAttribute('aria-label', options.label);
    const done = (files: File[] | undefined) => {
      if (choosing === input) choosing = undefined;
      resolve(files);
    };
    input.addEventListener('change', () => done([...(input.files ?? [])]));
    input.addEventListener('cancel', () => done(undefined));
    choosing = input;
    input.click();
  });
}
