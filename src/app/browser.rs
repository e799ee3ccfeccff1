//! The browser services the app uses: the URL fragment, TOML download, the file picker and
//! files dropped on the page.

use std::cell::RefCell;

use wasm_bindgen::prelude::*;

thread_local! {
    /// Name and text of the files the user picked or dropped, waiting for the app to take them.
    static PICKED: RefCell<Vec<(String, String)>> = const { RefCell::new(Vec::new()) };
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

/// Opens the browser's file picker for files of the types `accept` lists (`.toml,text/plain`);
/// the chosen file arrives in [`take_picked`].
pub fn pick_file(accept: &str) -> Result<(), String> {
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
    input.set_accept(accept);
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
            PICKED.with(|p| p.borrow_mut().push((file.name(), text)));
        });
    });
    input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
    on_change.forget();
    input.click();
    Ok(())
}

/// Reads a file dropped on the page; its text arrives in [`take_picked`].
pub fn read_dropped(file: egui::DroppedFileHandle) {
    wasm_bindgen_futures::spawn_local(async move {
        let name = file
            .path()
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let text = match file.bytes_async().await {
            Ok(bytes) => String::from_utf8_lossy(&bytes).into_owned(),
            Err(e) => format!("# could not read the file: {e}"),
        };
        PICKED.with(|p| p.borrow_mut().push((name, text)));
    });
}

/// The name and text of a file picked with [`pick_file`] or dropped, once, if `wanted` takes
/// its name.
pub fn take_picked(wanted: impl Fn(&str) -> bool) -> Option<(String, String)> {
    PICKED.with(|p| {
        let mut files = p.borrow_mut();
        let i = files.iter().position(|(name, _)| wanted(name))?;
        Some(files.remove(i))
    })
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
