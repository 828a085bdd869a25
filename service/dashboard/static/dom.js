// The page's element builder, one copy for every panel's module (app.js, live.js, hindcast.js).

// node("tr", { class: "x", onclick: fn }, child, "text"): an "on..." attribute is a listener
export function node(tag, attrs = {}, ...children) {
  const n = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") n.className = v;
    else if (k.startsWith("on")) n.addEventListener(k.slice(2), v);
    else n.setAttribute(k, v);
  }
  for (const c of children) n.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return n;
}
