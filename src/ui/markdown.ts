// Just enough Markdown for the bundled manual: headings, paragraphs, lists, tables, `code` and
// **bold**. Builds elements with textContent, so nothing in the text is ever parsed as markup.
import { h } from './dom.ts';

export function renderMarkdown(source: string): DocumentFragment {
  const out = document.createDocumentFragment();
  const lines = source.split('\n');
  let i = 0;
  while (i < lines.length) {
    const line = lines[i] as string;
    const heading = /^(#{1,4})\s+(.*)$/.exec(line);
    if (heading) {
      const level = Math.min(4, (heading[1] as string).length + 1) as 2 | 3 | 4;
      out.append(inline(h(`h${level}`), heading[2] as string));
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

function inline(el: HTMLElement, text: string): HTMLElement {
  const parts = text.split(/(`[^`]+`|\*\*[^*]+\*\*)/);
  for (const part of parts) {
    if (part.startsWith('`') && part.endsWith('`') && part.length > 1) el.append(h('code', {}, part.slice(1, -1)));
    else if (part.startsWith('**') && part.endsWith('**') && part.length > 3) el.append(h('strong', {}, part.slice(2, -2)));
    else if (part) el.append(part);
  }
  return el;
}
