// orient in the browser: OrientWeb.run(args, stdin) runs `orient ARGS... < STDIN` in the
// WebAssembly build of the very same sources as the binary (scripts/build-web.sh) and gives
// back { stdout, stderr, status }. Each run has a fresh instance of the module, so nothing
// carries over from one command to the next; the module is compiled once.
/* global createOrient */
(function (root) {
  'use strict';
  let compiled = null;  // the WebAssembly.Module of orient.wasm

  // Fetches and compiles orient.wasm (from `base`, the page's directory by default).
  async function load(base) {
    if (compiled) return;
    const url = (base || '.') + '/orient.wasm';
    if (typeof fetch === 'function' && !/^\//.test(url)) {
      const response = await fetch(url);
      if (!response.ok) throw new Error(url + ': ' + response.status);
      compiled = await WebAssembly.compile(await response.arrayBuffer());
    } else {  // node, for scripts: a path
      compiled = await WebAssembly.compile(require('fs').readFileSync(url));
    }
  }

  // Runs orient with `args` (an array of strings) on `stdin` (a string); resolves to
  // { stdout, stderr, status } with the exit status orient's main returned.
  async function run(args, stdin) {
    if (!compiled) throw new Error('OrientWeb.load() first');
    const input = new TextEncoder().encode(stdin || '');
    let at = 0;
    const out = [], err = [];
    let status = null;
    const options = {
      noInitialRun: true,
      print: () => {}, printErr: () => {},  // (the streams below carry every byte)
      instantiateWasm(imports, receive) {
        WebAssembly.instantiate(compiled, imports).then((instance) => receive(instance, compiled));
        return {};
      },
      preRun: [() => {
        options.FS.init(() => (at < input.length ? input[at++] : null),
                        (byte) => { if (byte !== null) out.push(byte & 255); },
                        (byte) => { if (byte !== null) err.push(byte & 255); });
      }],
      onExit: (code) => { status = code; },
      quit: (code, toThrow) => { status = code; throw toThrow; },
    };
    const instance = await createOrient(options);
    try {
      const returned = instance.callMain(args);
      if (status === null) status = returned;
    } catch (e) {
      if (status === null) {  // not an exit: a trap, which orient's main never lets through
        err.push(...new TextEncoder().encode('orient (web): ' + e + '\n'));
        status = 70;
      }
    }
    const text = (bytes) => new TextDecoder('utf-8').decode(new Uint8Array(bytes));
    return { stdout: text(out), stderr: text(err), status };
  }

  // The words of a command line as a shell splits simple ones: spaces apart, '...' and
  // "..." quoting (no escapes, no variables). `euler2quat 30 45 60`.
  function words(line) {
    const result = [];
    const re = /\s*(?:'([^']*)'|"([^"]*)"|(\S+))/g;
    let m, word = null, last = 0;
    while ((m = re.exec(line)) !== null && m[0] !== '') {
      const piece = m[1] !== undefined ? m[1] : m[2] !== undefined ? m[2] : m[3];
      const glued = m.index === last && !/^\s/.test(m[0]) && word !== null;  // a'b' is one word
      if (glued) word += piece; else { if (word !== null) result.push(word); word = piece; }
      last = re.lastIndex;
    }
    if (word !== null) result.push(word);
    return result;
  }

  // A line the words read back from: quoted where a word needs it.
  function line(args) {
    return args.map((a) => (a === '' || /[\s'"]/.test(a) ? (a.includes("'") ? '"' + a + '"' : "'" + a + "'") : a)).join(' ');
  }

  const api = { load, run, words, line };
  if (typeof module !== 'undefined' && module.exports) module.exports = api;
  root.OrientWeb = api;
})(typeof window !== 'undefined' ? window : globalThis);
