// The sweeps' Web Worker: its own instance of the page's wasm module computes the charts' rows,
// so the page's thread only draws them. The page first sends the compiled module, then jobs
// (JSON text); each row goes back as JSON text as soon as it is done. The protocol and the
// queue are Rust (src/app/sweep_worker.rs); this file only starts the instance and runs the
// queue a row at a time, yielding between rows so a newer job replaces an older one at once.
import init, { beamride_worker_post, beamride_worker_step } from "../pkg/beamride.js";

let ready = false;
const early = [];
// A zero-delay yield between rows (setTimeout would wait ≥ 4 ms once nested).
const tick = new MessageChannel();
let scheduled = false;
const schedule = () => {
  if (!scheduled) {
    scheduled = true;
    tick.port2.postMessage(null);
  }
};

const stop = (error) => {
  // Not a row: the page reads any other text as the reason the worker stopped.
  postMessage(`sweep worker stopped: ${error}`);
  close();
};

tick.port1.onmessage = () => {
  scheduled = false;
  try {
    const row = beamride_worker_step();
    if (row !== undefined) {
      postMessage(row);
      schedule();
    }
  } catch (error) {
    stop(error);
  }
};

self.onmessage = async (event) => {
  try {
    if (event.data instanceof WebAssembly.Module) {
      await init({ module_or_path: event.data });
      ready = true;
      early.splice(0).forEach(beamride_worker_post);
    } else if (!ready) {
      early.push(event.data);
      return;
    } else {
      beamride_worker_post(event.data);
    }
    schedule();
  } catch (error) {
    stop(error);
  }
};
