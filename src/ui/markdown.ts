// Just enough Markdown for the bundled manual: headings, paragraphs, lists, tables, `code`,
// **bold**, [links](#a-heading) and pictures on a line of their own, `![what it shows](manual-x.png)`
// (the docs/manual-*.png files, bundled by Vite; another name shows its description). Builds elements with textContent, so nothing in the text is
// ever parsed as markup. Headings get GitHub's anchors, so `#the-timeline` works here as on GitHub.
import { h } from './dom.ts';

/** The manual's pictures, by file name: Vite bundles them and gives their address. */
const PICTURES: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(import.meta.glob<string>('../../docs/manual-*.png', { eager: true, query: '?url', import: 'default' }))
    .map(([path, url]) => [path.slice(path.lastIndexOf('/') + 1), url]),
);
export const PICTURE = /^!\[([^\]]*)\]\(([^)\s]+)\)$/;

/** The bundled address of a manual picture (`manual-x.png`), undefined for a name not bundled. */
export function pictureUrl(file: string): string | undefined {
  return PICTURES[file];
}

export function renderMarkdown(source: string): DocumentFragment {
  const out = document.createDocumentFragment();
  const lines = source.split('\n');
  let i = 0;
  while (i < lines.length) {
    const line = lines[i] as string;
    const heading = /^(#{1,4})\s+(.*)$/.exec(line);
    if (heading) {
      const level = Math.min(4, (heading[1] as string).length + 1) as 2 | 3 | 4;
      const text = heading[2] as string;
      out.append(inline(h(`h${level}`, { id: `${ANCHOR_PREFIX}${slug(text)}`, tabindex: -1 }), text));
      i++;
    } else if (/^\s*[-*]\s+/.test(line)) {
      const ul = h('ul');
      while (i < lines.length && /^\s*[-*]\s+/.test(lines[i] as string)) {
        let text = (lines[i] as string).replace(/^\s*[-*]\s+/, '');
        i++;
        // Indented lines continue the item.
        while (i < lines.length && /^\s+\S/.test(lines[i] as string) && !/^\s*[-*]\s+/.test(lines[i] as string)) {
          text += ` ${(lines[i] as string).trim()}`;
          i++;
        }
        ul.append(inline(h('li'), text));
      }
      out.append(ul);
    } else if (line.startsWith('|')) {
      const table = h('table');
      let header = true;
      while (i < lines.length && (lines[i] as string).startsWith('|')) {
        const row = lines[i] as string;
        i++;
        if (/^\|[\s:|-]+\|$/.test(row)) continue;
        const tr = h('tr');
        for (const cell of row.slice(1, -1).split('|')) tr.append(inline(h(header ? 'th' : 'td'), cell.trim()));
        table.append(tr);
        header = false;
      }
      out.append(table);
    } else if (line.trim() === '') {
      i++;
    } else if (PICTURE.test(line.trim())) {
      const [, alt = '', file = ''] = PICTURE.exec(line.trim()) ?? [];
      const url = pictureUrl(file);
      out.append(url === undefined ? h('p', {}, alt) : h('figure', { class: 'manual-picture' }, h('img', { src: url, alt }), h('figcaption', {}, alt)));
      i++;
    } else {
      const para: string[] = [];
      while (i < lines.length && (lines[i] as string).trim() !== '' && !/^(#|\||\s*[-*]\s)/.test(lines[i] as string)) {
        para.push(lines[i] as string);
        i++;
      }
      out.append(inline(h('p'), para.join(' ')));
    }
  }
  return out;
}

/** Heading ids carry a prefix, so the manual's anchors never clash with the page's own ids. */
export const ANCHOR_PREFIX = 'manual-';

/** GitHub's heading anchor: lower case, punctuation dropped, spaces to hyphens. */
export function slug(text: string): string {
  return text.toLowerCase().replace(/[`*]/g, '').replace(/[^\p{L}\p{N}\s_-]/gu, '').trim().replace(/\s/g, '-');
}

const LINK = /^\[([^\]]+)\]\(([^)\s]+)\)$/;

function inline(el: HTMLElement, text: string): HTMLElement {
  const parts = text.split(/(`[^`]+`|\*\*[^*]+\*\*|\[[^\]]+\]\([^)\s]+\))/);
  for (const part of parts) {
    const link = LINK.exec(part);
    if (link) el.append(anchor(link[1] as string, link[2] as string));
    else if (part.startsWith('`') && part.endsWith('`') && part.length > 1) el.append(h('code', {}, part.slice(1, -1)));
    else if (part.startsWith('**') && part.endsWith('**') && part.length > 3) el.append(h('strong', {}, part.slice(2, -2)));
    else if (part) el.append(part);
  }
  return el;
}

/**
 * `#heading` links scroll to that heading inside the manual (and focus it), leaving the page's
 * address alone; other links open in a new tab.
 */
function anchor(label: string, href: string): HTMLAnchorElement {
  if (!href.startsWith('#')) return h('a', { href, target: '_blank', rel: 'noopener noreferrer' }, label);
  const a = h('a', { href }, label);
  a.addEventListener('click', (e) => {
    const root = a.getRootNode() as Document | DocumentFragment;
    const target = (a.closest('dialog') ?? root).querySelector<HTMLElement>(`#${CSS.escape(ANCHOR_PREFIX + href.slice(1))}`);
    if (!target) return;
    e.preventDefault();
    target.scrollIntoView({ block: 'start' });
    target.focus({ preventScroll: true });
  });
  return a;
}
