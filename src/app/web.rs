//! The browser entry point: starts the app on the page's canvas, and the exported state
//! functions the end-to-end test calls. (The browser services the app uses — URL fragment,
//! download, file picker — are in `browser`.)

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

use super::sweep_worker::WorkerQueue;

thread_local! {
    /// The sweep worker's jobs, in the worker's instance of this module (unused on the page).
    static WORKER_QUEUE: RefCell<WorkerQueue> = RefCell::new(WorkerQueue::default());
}

/// Starts the app on the page's canvas `#beamride_canvas`, with the scenario of the URL
/// fragment. A panic reaches the console through `console_error_panic_hook` and is shown on the
/// page ([`show_panic`]): the canvas then stops, and the reader must not be left at a frozen
/// picture. (Set before eframe's runner, whose own hook calls this one.)
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        show_panic(&info.to_string());
    }));
    wasm_bindgen_futures::spawn_local(async {
        // In the sweep worker there is no window: nothing to start.
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let canvas = document
            .get_element_by_id("beamride_canvas")
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok());
        let Some(canvas) = canvas else {
            show_loading_error(&document, "no canvas #beamride_canvas on the page");
            return;
        };
        let fragment = super::browser::read_hash().unwrap_or_default();
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(move |_cc| Ok(Box::new(super::BeamrideApp::from_fragment(&fragment)))),
            )
            .await;
        match started {
            Ok(()) => {
                if let Some(loading) = document.get_element_by_id("loading_text") {
                    loading.remove();
                }
            }
            Err(e) => show_loading_error(&document, &format!("the app failed to start: {e:?}")),
        }
    });
}

/// Puts `message` (a panic's) over the stopped canvas, in `#panic_text`, with what to do. In
/// the sweep worker there is no page: nothing is shown (the page falls back to sweeping itself).
fn show_panic(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let element = document.get_element_by_id("panic_text").or_else(|| {
        let element = document.create_element("div").ok()?;
        element.set_id("panic_text");
        document.body()?.append_child(&element).ok()?;
        Some(element)
    });
    if let Some(element) = element {
        element.set_text_content(Some(&format!(
            "beamride stopped on an internal error, which is a bug: {message}. Reload the \
             page to start again (the link in the address bar keeps your settings); the \
             browser's console has the details."
        )));
    }
}

/// Panics on purpose, for the browser test of [`show_panic`]: a panic inside the wasm module
/// must leave a readable message on the page, not a frozen canvas.
#[wasm_bindgen]
pub fn beamride_test_panic() {
    panic!("the browser test asked for a panic (beamride_test_panic)");
}

fn show_loading_error(document: &web_sys::Document, message: &str) {
    web_sys::console::error_1(&JsValue::from_str(message));
    if let Some(loading) = document.get_element_by_id("loading_text") {
        loading.set_inner_html(&format!("<p>{message}</p>"));
    }
}

/// The current scenario and its stationary RMS, as JSON in the shape `beamride rms --json`
/// prints (empty until the app has drawn its first frame).
#[wasm_bindgen]
pub fn beamride_state() -> String {
    super::exports::state()
}

/// The current scenario as TOML (what `beamride --scenario FILE.toml` reads).
#[wasm_bindgen]
pub fn beamride_scenario_toml() -> String {
    super::exports::toml()
}

/// The road's summary as JSON (what `beamride road --json` prints, digest included).
#[wasm_bindgen]
pub fn beamride_road() -> String {
    super::exports::road()
}

/// The frame-time readout as JSON (`frame_ms`, `worst_frame_ms`, `simulation_ms`, `steps`).
#[wasm_bindgen]
pub fn beamride_frame_time() -> String {
    super::exports::frame_time()
}

/// Where the widgets the browser test drives with the mouse were last drawn, as JSON
/// (`{"name": [left, top, right, bottom]}` in CSS pixels).
#[wasm_bindgen]
pub fn beamride_widgets() -> String {
    super::widget_rects::exported()
}

/// What the app last drew with, as JSON (`pixels_per_point`, `native_pixels_per_point`,
/// `zoom`, `width_points`), for the browser test's check that layout and canvas agree.
#[wasm_bindgen]
pub fn beamride_display() -> String {
    super::display::exported()
}

/// In the sweep worker: takes a job (JSON of a `SweepJob`) from the page, replacing the earlier
/// job of its study. An error names what was wrong with the message.
#[wasm_bindgen]
pub fn beamride_worker_post(message: &str) -> Result<(), JsValue> {
    WORKER_QUEUE
        .with(|q| q.borrow_mut().post(message))
        .map_err(|e| JsValue::from_str(&format!("not a sweep job: {e}")))
}

/// In the sweep worker: computes the next row (JSON of a `SweepRow`) for the page, or returns
/// nothing when every job is done.
#[wasm_bindgen]
pub fn beamride_worker_step() -> Option<String> {
    WORKER_QUEUE.with(|q| q.borrow_mut().step())
}
