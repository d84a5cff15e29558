// The SemSpec as a graph drawn in the page: its meaning, from the root's meaning pole, one
// column per distance from it, an arrow per role labelled with the role's name. Like the
// text view of `ecg chat :why`, constructions are left out (the tree shows the form), and
// so are slots that say nothing (no type, no value).
const SVG = 'http://www.w3.org/2000/svg';
const MAX_NODES = 120;

function el(name, attrs, text) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function label(node) {
  const type = node.type || '';
  const value = node.value !== undefined ? ` = ${node.value}` : '';
  return `${node.id}: ${type}${value}` || String(node.id);
}

// Breadth-first columns from the root.
function says(node) {
  return node && node.lattice !== 'construction' && (node.type || node.value !== undefined);
}

function columns(semspec) {
  const byId = new Map(semspec.nodes.map((n) => [n.id, n]));
  const root = byId.get(semspec.root);
  const start = root?.roles?.m !== undefined ? root.roles.m : semspec.root;
  const depth = new Map([[start, 0]]);
  const queue = [start];
  while (queue.length && depth.size < MAX_NODES) {
    const id = queue.shift();
    for (const target of Object.values(byId.get(id)?.roles || {})) {
      if (!depth.has(target) && says(byId.get(target))) {
        depth.set(target, depth.get(id) + 1);
        queue.push(target);
      }
    }
  }
  const cols = [];
  for (const [id, d] of depth) (cols[d] ||= []).push(byId.get(id));
  return { cols, depth, byId };
}

export function semspecSvg(semspec) {
  if (!semspec || !semspec.nodes || !semspec.nodes.length) return null;
  const { cols, depth, byId } = columns(semspec);
  const colWidth = 280, rowHeight = 34, boxH = 22;
  const pos = new Map();
  cols.forEach((col, c) => col.forEach((n, r) => pos.set(n.id, { x: 10 + c * colWidth, y: 10 + r * rowHeight })));
  const height = 20 + Math.max(...cols.map((c) => c.length)) * rowHeight;
  const svg = el('svg', { width: 20 + cols.length * colWidth, height, class: 'semspec-graph',
                          viewBox: `0 0 ${20 + cols.length * colWidth} ${height}` });
  svg.appendChild(el('defs', {})).appendChild(
    el('marker', { id: 'arrow', markerWidth: 8, markerHeight: 8, refX: 7, refY: 3, orient: 'auto' }))
    .appendChild(el('path', { d: 'M0,0 L7,3 L0,6 z', fill: '#777' }));
  for (const [id, p] of pos) {
    for (const [role, target] of Object.entries(byId.get(id).roles || {})) {
      const q = pos.get(target);
      if (!q || depth.get(target) <= depth.get(id)) continue;  // draw the tree edges only
      const x1 = p.x + 180, y1 = p.y + boxH / 2, x2 = q.x, y2 = q.y + boxH / 2;
      svg.appendChild(el('line', { x1, y1, x2, y2, stroke: '#999', 'marker-end': 'url(#arrow)' }));
      // The role's name at the arrow's head: every target has a row of its own.
      svg.appendChild(el('text', { x: x2 - 6, y: y2 - 3, 'font-size': 10, fill: '#555',
                                   'text-anchor': 'end' }, role));
    }
  }
  for (const [id, p] of pos) {
    const n = byId.get(id);
    const g = el('g', { class: `node ${n.lattice || ''}`, 'data-id': id });
    g.appendChild(el('rect', { x: p.x, y: p.y, width: 180, height: boxH, rx: 4,
                               fill: n.lattice === 'construction' ? '#eef' : '#efe', stroke: '#789' }));
    g.appendChild(el('text', { x: p.x + 5, y: p.y + 15, 'font-size': 11 }, label(n).slice(0, 30)));
    svg.appendChild(g);
  }
  return svg;
}
