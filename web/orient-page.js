// The page: a form that builds an orient command line, the result of running it in the
// WebAssembly orient (orient-web.js), and a picture of the rotation it gives, drawn from
// what orient itself writes for it (the matrix and the axis). Deep links:
//   index.html?args=euler2quat%2030%2045%2060&stdin=...   runs those on load.
/* global OrientWeb */
(function () {
  'use strict';
  const $ = (id) => document.getElementById(id);
  let reps = [];  // the representations, as orient --help names them
  const FLAGS = [['--radians', 'radians'], ['--scalar-last', 'x y z w'], ['--row-vectors', 'row vectors'],
    ['--column-major', 'column major'], ['--4x4', '4x4'], ['--canonical', 'w ≥ 0'], ['--exact', 'exact doubles']];
  // Options of the output side, left out of the picture's runs (which set --to themselves):
  // those orient's help lists under the output's headings, and whether each takes a value.
  const OUTPUT = new Map([['--to', true]]);
  const SCALE = 90;  // pixels a unit
  const COS30 = Math.sqrt(3) / 2;

  // Seen from (1, 1, 1): x down-left, y down-right, z up (SVG's y points down).
  function project(v) {
    return [SCALE * (v[1] - v[0]) * COS30, -SCALE * (v[2] - (v[0] + v[1]) / 2)];
  }

  function option(select, value, label) {
    const o = document.createElement('option');
    o.value = value;
    o.textContent = label || value;
    select.appendChild(o);
  }

  // The command line the form says.
  function formArgs() {
    const command = $('command').value;
    const values = OrientWeb.words($('values').value);
    const stream = $('stdin').value.trim() !== '';
    const args = command === 'explain' ? ['explain', 'convert'] : [command];
    const real = command === 'explain' ? 'convert' : command;
    args.push('--from', $('from').value);
    if (['convert', 'compose', 'inverse', 'interp', 'swing-twist'].includes(real)) args.push('--to', $('to').value);
    if (real === 'interp') args.push('--at', $('at').value);
    if (real === 'swing-twist') args.push('--axis', $('axis').value);
    if ($('preset').value) args.push('--preset', $('preset').value);
    if ($('to-preset').value && real !== 'check' && real !== 'rotate') args.push('--to-preset', $('to-preset').value);
    if ($('order').value.trim()) args.push('--order', $('order').value.trim());
    for (const [flag] of FLAGS) {
      if ($('flag' + flag).checked) args.push(flag);
    }
    if (!stream || command === 'explain') args.push(...values);
    return args;
  }

  // ["euler2quat", "euler", "quat"] for a conversion's name, else null.
  function a2b(name) {
    const [from, to, more] = name.split('2');
    return more === undefined && reps.includes(from) && reps.includes(to) ? [name, from, to] : null;
  }

  function numbers(line) {
    return line.trim().split(/[\s,]+/).filter((w) => w !== '' && !isNaN(Number(w)));
  }

  function svg(name, attributes) {
    const e = document.createElementNS('http://www.w3.org/2000/svg', name);
    for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
    return e;
  }

  // Draws the columns of R (the images of x, y, z) and the rotation axis.
  function draw(columns, axis, angle) {
    const view = $('view');
    view.replaceChildren();
    const colours = ['#d62728', '#2ca02c', '#1f77b4'];
    ['x', 'y', 'z'].forEach((name, k) => {
      const unit = [0, 0, 0];
      unit[k] = 1;
      const [fx, fy] = project(unit);
      view.appendChild(svg('line', { x1: 0, y1: 0, x2: fx, y2: fy, class: 'fixed', stroke: colours[k] }));
    });
    if (axis) {
      const a = axis.map(Number);
      const [x1, y1] = project(a.map((c) => -1.2 * c));
      const [x2, y2] = project(a.map((c) => 1.2 * c));
      view.appendChild(svg('line', { id: 'rotation-axis', x1, y1, x2, y2, 'data-axis': axis.join(' '),
        'data-angle': angle, class: 'axis' }));
    }
    ['x', 'y', 'z'].forEach((name, k) => {
      const end = columns[k];
      const [x2, y2] = project(end.map(Number));
      view.appendChild(svg('line', { id: 'axis-' + name, x1: 0, y1: 0, x2, y2, 'data-end': end.join(' '),
        stroke: colours[k], class: 'rotated' }));
      const label = svg('text', { x: x2 * 1.12, y: y2 * 1.12, fill: colours[k] });
      label.textContent = name;
      view.appendChild(label);
    });
  }

  // The rotation a command gives, as orient writes it: its matrix (column vectors, row by
  // row) and its axis and angle, from runs of the same command with only the output's
  // representation changed. Streams: the first record.
  async function picture(args, stdin) {
    let a = args.slice();
    if (a[0] === 'explain') a.shift();
    const pair = a2b(a[0] || '');
    if (pair) a.splice(0, 1, 'convert', '--from', pair[1]);
    const caption = $('view-caption');
    if (!['convert', 'compose', 'inverse', 'interp'].includes(a[0])) {
      $('view').replaceChildren();
      caption.textContent = a[0] ? 'No rotation to draw for ' + a[0] + '.' : '';
      return;
    }
    const kept = [];
    for (let i = 0; i < a.length; ++i) {
      const name = a[i].split('=')[0];
      if (!OUTPUT.has(name)) {
        kept.push(a[i]);
      } else if (OUTPUT.get(name) && !a[i].includes('=')) {
        ++i;  // (its value)
      }
    }
    const head = stdin.split('\n').slice(0, 2).join('\n') + '\n';  // a header and a record
    const input = stdin.trim() === '' ? '' : head;
    const asText = ['--output-format', 'text', '--exact'];
    const mat = await OrientWeb.run(kept.concat(['--to', 'mat', '--to-column-vectors', '--to-row-major'], asText), input);
    const axis = await OrientWeb.run(kept.concat(['--to', 'axis', '--to-degrees'], asText), input);
    let m = mat.status === 0 ? numbers(mat.stdout.split('\n')[0]) : [];
    if (m.length === 16 || m.length === 17) m = m.slice(m.length - 16).filter((_, i) => i % 4 !== 3 && i < 12);
    m = m.slice(m.length - 9);
    if (m.length !== 9) {
      $('view').replaceChildren();
      caption.textContent = 'No rotation to draw.';
      return;
    }
    const columns = [0, 1, 2].map((k) => [m[k], m[3 + k], m[6 + k]]);
    const ax = axis.status === 0 ? numbers(axis.stdout.split('\n')[0]) : [];
    const [x, y, z, angle] = ax.slice(ax.length - 4);
    draw(columns, ax.length >= 4 ? [x, y, z] : null, angle);
    caption.textContent = ax.length >= 4 ? 'A rotation of ' + angle + '° about (' + [x, y, z].join(', ') + ').' : '';
  }

  // The form set from a command line (a deep link's), as far as the form can say it.
  function showArgs(args) {
    let a = args.slice();
    let command = a.shift() || '';
    if (command === 'explain') command = (a.shift(), 'explain');
    const pair = a2b(command);
    if (pair) {
      command = 'convert';
      $('from').value = pair[1];
      $('to').value = pair[2];
    }
    if (![...$('command').options].some((o) => o.value === command)) return;
    $('command').value = command;
    const values = [];
    const fields = { '--from': 'from', '--to': 'to', '--preset': 'preset', '--to-preset': 'to-preset',
      '--order': 'order', '--at': 'at', '--axis': 'axis' };
    for (let i = 0; i < a.length; ++i) {
      if (fields[a[i]] && i + 1 < a.length) {
        $(fields[a[i]]).value = a[++i];
      } else if ($('flag' + a[i])) {
        $('flag' + a[i]).checked = true;
      } else if (!a[i].startsWith('--')) {
        values.push(a[i]);
      }
    }
    $('values').value = values.join(' ');
  }

  function link(args, stdin) {
    const params = new URLSearchParams();
    params.set('args', OrientWeb.line(args));
    if (stdin) params.set('stdin', stdin);
    return location.pathname + '?' + params.toString();
  }

  let running = Promise.resolve();
  function run() {
    running = running.then(async () => {
      const args = OrientWeb.words($('args').value);
      const stdin = $('stdin').value;
      const output = $('output');
      delete output.dataset.status;
      const r = await OrientWeb.run(args, stdin);
      output.textContent = r.stdout;
      $('errors').textContent = r.stderr;
      $('link').href = link(args, stdin);
      const download = $('download');
      download.hidden = stdin.trim() === '' || r.stdout === '';
      if (!download.hidden) {
        if (download.href) URL.revokeObjectURL(download.href);
        download.href = URL.createObjectURL(new Blob([r.stdout], { type: 'text/plain' }));
      }
      await picture(args, stdin);
      output.dataset.status = String(r.status);  // last: the page is done with this run
    }).catch((e) => {
      $('errors').textContent = String(e);
      $('output').dataset.status = '70';
    });
    return running;
  }

  let timer = null;
  // The fields only one command takes.
  function fieldsShown() {
    $('at-label').hidden = $('command').value !== 'interp';
    $('axis-label').hidden = $('command').value !== 'swing-twist';
  }

  function changed() {  // the form changed: a new command line, run shortly after
    fieldsShown();
    $('args').value = OrientWeb.line(formArgs());
    clearTimeout(timer);
    timer = setTimeout(run, 250);
  }

  function readFile(file) {
    file.text().then((text) => {
      $('stdin').value = text;
      $('download').download = file.name.replace(/(\.[^.]*)?$/, '-orient$1');
      changed();
    });
  }

  async function start() {
    await OrientWeb.load(location.pathname.replace(/\/[^/]*$/, '') || '.');
    // The values of --from and --order as orient's own help lists them (from its tables).
    const help = (await OrientWeb.run(['convert', '--help'], '')).stdout;
    const values = (flag, type) => {
      const m = new RegExp('^\\s+' + flag + ' ' + type + ' .*: ([A-Za-z ]+?)(?: \\(default [^)]*\\))?$', 'm').exec(help);
      if (!m) throw new Error('orient convert --help lists no values of ' + flag);
      return m[1].split(' ');
    };
    // The output side: the options under the headings of the output's conventions and of
    // Output, a value when help names one (--to-order SEQ).
    let heading = '';
    for (const line of help.split('\n')) {
      const h = /^(\S.*):$/.exec(line);
      if (h) heading = h[1];
      const o = /^\s+(--[a-z0-9-]+)( [A-Z|,.]+)?\s/.exec(line);
      if (o && (heading.startsWith('Conventions of the output') || heading === 'Output')) OUTPUT.set(o[1], !!o[2]);
    }
    reps = values('--from', 'REP');
    for (const id of ['from', 'to']) reps.forEach((r) => option($(id), r));
    option($('to'), 'all');
    $('to').value = 'quat';
    values('--order', 'SEQ').forEach((o) => option($('orders'), o));
    for (const [flag, label] of FLAGS) {
      const l = document.createElement('label');
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.id = 'flag' + flag;
      l.append(box, ' ' + label + ' ', Object.assign(document.createElement('code'), { textContent: flag }));
      $('flags').appendChild(l);
    }
    const presets = await OrientWeb.run(['presets'], '');  // orient's own list
    for (const line of presets.stdout.split('\n')) {
      const m = /^(\S+)\s{2,}(.*)$/.exec(line);
      if (m) { option($('preset'), m[1], m[1] + ': ' + m[2]); option($('to-preset'), m[1], m[1]); }
    }
    $('form').addEventListener('input', (e) => { if (e.target.id !== 'args') changed(); });
    $('form').addEventListener('change', (e) => { if (e.target.id !== 'args' && e.target.id !== 'file') changed(); });
    $('form').addEventListener('submit', (e) => { e.preventDefault(); run(); });
    $('file').addEventListener('change', () => { if ($('file').files[0]) readFile($('file').files[0]); });
    $('stdin').addEventListener('dragover', (e) => e.preventDefault());
    $('stdin').addEventListener('drop', (e) => {
      e.preventDefault();
      if (e.dataTransfer.files[0]) readFile(e.dataTransfer.files[0]);
    });
    const params = new URLSearchParams(location.search);
    if (params.has('stdin')) $('stdin').value = params.get('stdin');
    if (params.has('args')) showArgs(OrientWeb.words(params.get('args')));
    fieldsShown();
    $('args').value = params.has('args') ? params.get('args') : OrientWeb.line(formArgs());
    document.body.dataset.loadMs = performance.now().toFixed(0);  // from navigation to ready
    await run();
  }

  start().catch((e) => { $('errors').textContent = 'The page could not start orient: ' + e; });
})();
