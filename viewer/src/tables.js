// Sortable tables: a click on a header sorts the body by that column (numbers by value, the
// rest as text); a second click reverses the order.

// The number a cell shows ("12.3 mm", "4.5x", "1,234"), or NaN when it shows none.
function cellNumber(text) {
  const m = text.replace(/,/g, '').match(/-?\d+(\.\d+)?([eE][-+]?\d+)?/);
  return m ? parseFloat(m[0]) : NaN;
}

export function initTables(root) {
  for (const table of root.querySelectorAll('table')) {
    const head = table.tHead;
    const body = table.tBodies[0];
    if (!head || !body) continue;
    const cells = head.rows[0] ? head.rows[0].cells : [];
    for (let c = 0; c < cells.length; c++) {
      const th = cells[c];
      th.classList.add('mb-sortable');
      th.title = 'sort by this column';
      th.addEventListener('click', () => {
        const asc = th.dataset.sort !== 'asc';
        for (const other of cells) delete other.dataset.sort;
        th.dataset.sort = asc ? 'asc' : 'desc';
        const rows = Array.from(body.rows);
        const numeric = rows.every((r) => r.cells[c] && (r.cells[c].textContent.trim() === '' || r.cells[c].textContent.trim() === '–' || !Number.isNaN(cellNumber(r.cells[c].textContent))));
        rows.sort((a, b) => {
          const x = a.cells[c] ? a.cells[c].textContent.trim() : '';
          const y = b.cells[c] ? b.cells[c].textContent.trim() : '';
          let d;
          if (numeric) {
            const nx = cellNumber(x);
            const ny = cellNumber(y);
            // cells without a number go last in either order
            if (Number.isNaN(nx) && Number.isNaN(ny)) d = 0;
            else if (Number.isNaN(nx)) return 1;
            else if (Number.isNaN(ny)) return -1;
            else d = nx - ny;
          } else {
            d = x.localeCompare(y);
          }
          return asc ? d : -d;
        });
        for (const r of rows) body.appendChild(r);
      });
    }
  }
}
