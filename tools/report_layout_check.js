// Injected into a copy of report.html by tools/check_report_browser.sh. After the page has
// loaded, it measures the layout at the window's width and writes its findings as JSON into
// <pre id="layout-check">, which the script reads back from chromium --dump-dom.
(function () {
  function check() {
    var problems = [];
    var viewport = document.documentElement.clientWidth;
    var images = Array.prototype.slice.call(document.images);
    images.forEach(function (img, i) {
      if (!img.complete || img.naturalWidth === 0) {
        problems.push("image " + (i + 1) + " (" + (img.alt || "no alt") + ") did not load");
      } else if (img.getBoundingClientRect().right > viewport + 0.5) {
        problems.push("image " + (i + 1) + " (" + img.alt + ") extends past the page edge");
      }
    });
    document.querySelectorAll(".missing-image").forEach(function (p) {
      problems.push("report says: " + p.textContent.trim());
    });
    var tables = document.querySelectorAll("table");
    tables.forEach(function (t, i) {
      var box = t.getBoundingClientRect();
      var room = t.parentElement.clientWidth;
      if (box.right > viewport + 0.5 || t.scrollWidth > room + 0.5) {
        problems.push("table " + (i + 1) + " is " + Math.round(t.scrollWidth) +
          " px wide in " + room + " px (right edge at " + Math.round(box.right) + " px)");
      }
    });
    var page = document.documentElement.scrollWidth;
    if (page > viewport) {
      problems.push("horizontal overflow: page " + page + " px wide, window " + viewport + " px");
    }
    var links = document.querySelectorAll("a[href^='#']");
    links.forEach(function (a) {
      var id = decodeURIComponent(a.getAttribute("href").slice(1));
      if (!document.getElementById(id)) {
        problems.push("contents link #" + id + " has no target");
      }
    });
    if (!document.getElementById("contents")) {
      problems.push("no table of contents (nav#contents)");
    }
    var out = document.createElement("pre");
    out.id = "layout-check";
    out.textContent = JSON.stringify({
      viewport_px: viewport,
      page_width_px: page,
      images: images.length,
      tables: tables.length,
      contents_links: links.length,
      problems: problems
    });
    document.body.appendChild(out);
  }
  if (document.readyState === "complete") {
    check();
  } else {
    window.addEventListener("load", check);
  }
})();
