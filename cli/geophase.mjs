#!/usr/bin/env node
// geophase command-line interface: the nodejs build of the same Rust crate as the page.
//
//   node cli/geophase.mjs COMMAND [FLAGS]      (node cli/geophase.mjs --help)
//
// Contract (fixed; later versions only add commands, flags and substrates):
//   - every successful command prints exactly one JSON document on stdout, exit 0;
//   - errors print one line on stderr, naming the file (and line) where there is one;
//     exit 2 = bad usage or bad input, exit 1 = internal error ("internal error: ...").
//
// Commands, flags and the exit-code mapping live in cli/main.mjs.
import { run } from './main.mjs';

process.exitCode = await run(process.argv.slice(2), process);
