// Tables of class "sortable" sort by a column when its header is clicked (again: the other way).
// A cell's data-sort attribute, when present, is its value for sorting (a number written by the
// report in full precision); otherwise its text.

/** Orders two cells' sort keys: numbers before text, numbers by value, text in natural order. */
export function compareKeys(a, b) {
  const na = a === '' ? NaN : Number(a);
  const nb = b === '' ? NaN : Number(b);
  const aNumber = Number.isFinite(na);
  const bNumber = Number.isFinite(nb);
  if (aNumber && bNumber) return na - nb;
  if (aNumber !== bNumber) return aNumber ? -1 : 1;
  return String(a).localeCompare(String(b), undefined, { numeric: true });
}

/** The rows' order when sorted by key, ascending or not; a stable sort of row indices. */
export function sortedOrder(keys, ascending) {
  const order = keys.map((_, i) => i);
  order.sort((i, j) => {
    const c = compareKeys(keys[i], keys[j]);
    return (ascending ? c : -c) || i - j;
  });
  return order;
}

function cellKey(row, column) {
  const cell = row.cells[column];
  if (!cell) return '';
  return cell.dataset.sort ?? cell.textContent.trim();
}

/** Makes `table`'s header cells sort its body's rows. */
export function makeSortable(table) {
  const body = table.tBodies[0];
  const headers = table.tHead ? Array.from(table.tHead.rows[0].cells) : [];
  headers.forEach((header, column) => {
    header.setAttribute('role', 'button');
    header.tabIndex = 0;
    const sort = () => {
      const ascending = header.getAttribute('aria-sort') !== 'ascending';
      const rows = Array.from(body.rows);
      const order = sortedOrder(rows.map((r) => cellKey(r, column)), ascending);
      for (const h of headers) h.removeAttribute('aria-sort');
      header.setAttribute('aria-sort', ascending ? 'ascending' : 'descending');
      for (const i of order) body.appendChild(rows[i]);
    };
    header.addEventListener('click', sort);
    header.addEventListener('keydown', (e) => {
      if (e.key === 'Enter' || e.key === ' ') {
        e.preventDefault();
        sort();
      }
    });
  });
}
