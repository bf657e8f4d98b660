// Renders the formulas of the page with the KaTeX copy the site carries (docs/hooks/katex.py).
// pymdownx.arithmatex (generic mode) writes each one as TeX: \( ... \) in a span.arithmatex for
// inline math, \[ ... \] in a div.arithmatex for a displayed equation.
(function () {
  "use strict";

  function renderAll(root) {
    root.querySelectorAll(".arithmatex").forEach(function (el) {
      var display = el.tagName === "DIV";
      var tex = el.textContent.trim();
      tex = display ? tex.replace(/^\\\[/, "").replace(/\\\]$/, "") : tex.replace(/^\\\(/, "").replace(/\\\)$/, "");
      // a formula KaTeX cannot parse shows its TeX in red with the reason, instead of breaking the page
      katex.render(tex, el, { displayMode: display, throwOnError: false, strict: "ignore" });
    });
  }

  if (typeof document$ !== "undefined") {
    document$.subscribe(function () { renderAll(document); }); // Material's instant navigation
  } else {
    document.addEventListener("DOMContentLoaded", function () { renderAll(document); });
  }
})();
