//! The browser services the app uses: the URL fragment, TOML download and the file picker.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

thread_local! {
    /// Text of the last file the user picked, waiting for the app to take it.
    static PICKED: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// The URL fragment without `#`, if any.
pub fn read_hash() -> Option<String> {
    let hash = web_sys::window()?.location().hash().ok()?;
    Some(hash.strip_prefix('#').unwrap_or(&hash).to_owned())
}

/// Replaces the URL fragment without adding a history entry.
pub fn write_hash(fragment: &str) {
    if let Some(w) = web_sys::window()
        && let Ok(history) = w.history()
    {
        let url = if fragment.is_empty() {
            let loc = w.location();
            format!(
                "{}{}",
                loc.pathname().unwrap_or_default(),
                loc.search().unwrap_or_default()
            )
        } else {
            format!("#{fragment}")
        };
        let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(&url));
    }
}

/// The page's address without the fragment.
pub fn page_address() -> String {
    web_sys::window()
        .and_then(|w| {
            let loc = w.location();
            Some(format!("{}{}", loc.origin().ok()?, loc.pathname().ok()?))
        })
        .unwrap_or_default()
}

/// Offers `text` as a file download named `name`.
pub fn download(name: &str, text: &str) -> Result<(), String> {
    let fail = |e: JsValue| format!("download failed: {e:?}");
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let parts = js_sys::Array::of1(&JsValue::from_str(text));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("application/toml");
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options).map_err(fail)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(fail)?
        .dyn_into()
        .map_err(|_| "not an anchor".to_owned())?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    web_sys::Url::revoke_object_url(&url).map_err(fail)?;
    Ok(())
}

/// Opens the browser's file picker; the text of the chosen file arrives in [`take_picked`].
pub fn pick_file() -> Result<(), String> {
    let fail = |e: JsValue| format!("cannot open a file: {e:?}");
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let input: web_sys::HtmlInputElement = document
        .create_element("input")
        .map_err(fail)?
        .dyn_into()
        .map_err(|_| "not an input".to_owned())?;
    input.set_type("file");
    input.set_accept(".toml,text/plain");
    let target = input.clone();
    let on_change: Closure<dyn FnMut()> = Closure::once(move || {
        let Some(file) = target.files().and_then(|f| f.get(0)) else {
            return;
        };
        wasm_bindgen_futures::spawn_local(async move {
            let text = wasm_bindgen_futures::JsFuture::from(file.text()).await;
            let text = match text {
                Ok(t) => t.as_string().unwrap_or_default(),
                Err(e) => format!("# could not read the file: {e:?}"),
            };
            PICKED.with(|p| *p.borrow_mut() = Some(text));
        });
    });
    input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
    on_change.forget();
    input.click();
    Ok(())
}

/// The text of a file picked with [`pick_file`], once.
pub fn take_picked() -> Option<String> {
    PICKED.with(|p| p.borrow_mut().take())
}

/// The canvas's backing-store width (device pixels) and its size on the page (CSS pixels):
/// what [`super::display::consistent_input`] derives the pixels per point from.
pub fn canvas_metrics() -> Option<(u32, egui::Vec2)> {
    let canvas = web_sys::window()?
        .document()?
        .get_element_by_id("beamride_canvas")?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .ok()?;
    let r = canvas.get_bounding_client_rect();
    Some((
        canvas.width(),
        egui::vec2(r.width() as f32, r.height() as f32),
    ))
}
