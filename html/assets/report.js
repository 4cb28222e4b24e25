// The player of mrdfs's HTML report (docs/html-report.md). It reads the
// animations from the page's JSON data (id "mrdfs-data") and draws each one's
// frames: the robots at their vertices or on their edges, the device of the
// vertex hovered or clicked, the frame where the claim breaks. A synchronous
// execution, an asynchronous one (event by event) and a lasso (frames with
// "loop_from") are all just frames: nothing below depends on which.
(function () {
  'use strict';
  const SVG = 'http://www.w3.org/2000/svg';
  const COLOURS = ['#d62728', '#1f77b4', '#2ca02c', '#9467bd', '#ff7f0e',
                   '#17becf', '#e377c2', '#8c564b', '#bcbd22', '#7f7f7f'];
  const STEP_MS = 700;

  function svgElement(name, attributes, parent) {
    const e = document.createElementNS(SVG, name);
    for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
    if (parent) parent.appendChild(e);
    return e;
  }

  function text(value) {
    return String(value).replace(/[&<>"]/g, c => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c]));
  }

  class Player {
    constructor(animation, root) {
      this.animation = animation;
      this.frames = animation.frames;
      this.root = root;
      this.svg = root.querySelector('svg.instance');
      this.radius = animation.layout.radius;
      this.centres = animation.layout.vertices;
      this.paths = [];
      for (const path of root.querySelectorAll('path.edge')) this.paths[Number(path.dataset.edge)] = path;
      this.lengths = this.paths.map(p => p.getTotalLength());
      this.slider = root.querySelector('.slider');
      this.label = root.querySelector('.frame-label');
      this.eventLine = root.querySelector('.event');
      this.banner = root.querySelector('.break-banner');
      this.device = root.querySelector('.device');
      this.playButton = root.querySelector('[data-action="play"]');
      // The slider and the timeline (one cell per frame, the claim's breaking
      // frames marked) come from the frames alone.
      this.slider.max = this.last();
      const strip = root.querySelector('.timeline');
      this.timeline = this.frames.map((frame, f) => {
        const cell = document.createElement('span');
        cell.dataset.frame = f;
        cell.title = frame.label;
        if (frame.breaks.includes(animation.claim)) cell.className = 'break';
        strip.appendChild(cell);
        return cell;
      });
      this.frame = 0;
      this.playing = false;
      this.selected = null;
      this.hovered = null;
      this.drawPorts();
      this.drawRobots();
      this.wire();
      this.show(0);
    }

    last() { return this.frames.length - 1; }

    // The point at `fraction` of edge `edge`'s path, measured from vertex `from`.
    pointOnEdge(edge, from, fraction) {
      const tail = this.animation.graph.edges[edge].tail;
      const s = from === tail ? fraction : 1 - fraction;
      const p = this.paths[edge].getPointAtLength(s * this.lengths[edge]);
      return [p.x, p.y];
    }

    // Robots sharing a vertex stand on a small circle around its centre.
    offset(frame, robot, vertex) {
      const here = [];
      this.frames[frame].robots.forEach((r, i) => { if (r.vertex === vertex) here.push(i); });
      if (here.length < 2) return [0, 0];
      const angle = 2 * Math.PI * here.indexOf(robot) / here.length - Math.PI / 2;
      const d = this.radius * 0.62;
      return [d * Math.cos(angle), d * Math.sin(angle)];
    }

    // Where robot i is drawn in frame f: {anchor, offset}.
    place(f, i) {
      const r = this.frames[f].robots[i];
      if (r.vertex !== undefined) {
        return {anchor: this.centres[r.vertex], offset: this.offset(f, i, r.vertex)};
      }
      return {anchor: this.pointOnEdge(r.edge, r.from, 0.5), offset: [0, 0]};
    }

    // Where robot i is drawn a fraction a of the way from frame f to frame g,
    // the frame after it (f + 1, or a lasso's loop start).
    between(f, g, i, a) {
      const now = this.frames[f].robots[i], next = this.frames[g].robots[i];
      const p0 = this.place(f, i), p1 = this.place(g, i);
      const onEdge = r => r.vertex === undefined;
      // The edge it travels on, from which end, and how far along at 0 and at 1.
      let route = null;
      if (next.arrived) {
        route = {edge: next.arrived.edge, from: next.arrived.from, s0: onEdge(now) ? 0.5 : 0, s1: 1};
      } else if (onEdge(next) && !onEdge(now)) {
        route = {edge: next.edge, from: next.from, s0: 0, s1: 0.5};
      } else if (onEdge(next) && onEdge(now) && now.edge === next.edge && now.from !== next.from) {
        // A bounce while travelling: to the far end and straight back.
        route = {edge: now.edge, from: now.from, s0: 0.5, s1: 0.5, bounce: true};
      }
      let point = null;
      if (route) {
        const s = route.bounce ? 0.5 + 0.5 * (1 - Math.abs(2 * a - 1)) : route.s0 + (route.s1 - route.s0) * a;
        point = this.pointOnEdge(route.edge, route.from, s);
        // Robots keep to the right of their way, so that two crossing one edge
        // in opposite directions (SEMANTICS.md step 1) pass side by side.
        const ahead = this.pointOnEdge(route.edge, route.from, Math.min(1, s + 0.02));
        const behind = this.pointOnEdge(route.edge, route.from, Math.max(0, s - 0.02));
        const dx = ahead[0] - behind[0], dy = ahead[1] - behind[1], norm = Math.hypot(dx, dy) || 1;
        const side = this.radius * 0.4 * Math.sin(Math.PI * a);
        point = [point[0] - dy / norm * side, point[1] + dx / norm * side];
      }
      const blend = (u, v) => [u[0] + (v[0] - u[0]) * a, u[1] + (v[1] - u[1]) * a];
      const offset = blend(p0.offset, p1.offset);
      const base = point || blend(p0.anchor, p1.anchor);
      return [base[0] + offset[0], base[1] + offset[1]];
    }

    drawPorts() {
      const layer = this.svg.querySelector('g.ports');
      this.portLabels = [];
      this.animation.graph.ports.forEach((ports, v) => {
        this.portLabels[v] = ports.map((port, p) => {
          const distance = (this.radius + 9) / this.lengths[port.edge];
          const [x, y] = this.pointOnEdge(port.edge, v, Math.min(0.45, distance));
          const label = svgElement('text', {x: x.toFixed(1), y: y.toFixed(1), class: 'port',
                                            'data-vertex': v, 'data-port': p}, layer);
          label.textContent = p;
          return label;
        });
      });
    }

    drawRobots() {
      const layer = this.svg.querySelector('g.robots');
      this.robots = [];
      for (let i = 0; i < this.animation.robots; ++i) {
        const g = svgElement('g', {class: 'robot', 'data-robot': i}, layer);
        svgElement('circle', {r: (this.radius * 0.42).toFixed(1), fill: COLOURS[i % COLOURS.length]}, g);
        svgElement('text', {}, g).textContent = 'r' + i;
        this.robots.push(g);
      }
    }

    wire() {
      const action = {
        first: () => { this.pause(); this.show(0); },
        back: () => { this.pause(); this.show(Math.max(0, this.frame - 1)); },
        play: () => { this.playing ? this.pause() : this.play(); },
        step: () => { this.pause(); this.show(this.successor(this.frame)); },
        last: () => { this.pause(); this.show(this.last()); },
      };
      for (const button of this.root.querySelectorAll('[data-action]'))
        button.addEventListener('click', action[button.dataset.action]);
      this.slider.addEventListener('input', () => { this.pause(); this.show(Number(this.slider.value)); });
      this.timeline.forEach((cell, f) => cell.addEventListener('click', () => { this.pause(); this.show(f); }));
      for (const vertex of this.svg.querySelectorAll('g.vertex')) {
        const v = Number(vertex.dataset.vertex);
        vertex.addEventListener('click', () => { this.selected = this.selected === v ? null : v; this.showDevice(); });
        vertex.addEventListener('mouseenter', () => { this.hovered = v; this.showDevice(); });
        vertex.addEventListener('mouseleave', () => { this.hovered = null; this.showDevice(); });
      }
    }

    // The frame after f: the next one, or at the end of a lasso its loop's start.
    successor(f) {
      if (f < this.last()) return f + 1;
      return this.animation.loop_from === null ? f : this.animation.loop_from;
    }

    // Draws the robots a fraction a (0 <= a < 1) of the way from frame f to the next.
    render(f, a) {
      const next = this.successor(f);
      this.robots.forEach((g, i) => {
        let x, y;
        if (a > 0 && next !== f) {
          [x, y] = this.between(f, next, i, a);
        } else {
          const p = this.place(f, i);
          x = p.anchor[0] + p.offset[0];
          y = p.anchor[1] + p.offset[1];
        }
        g.setAttribute('transform', `translate(${x.toFixed(2)},${y.toFixed(2)})`);
      });
    }

    show(f) {
      this.frame = f;
      const frame = this.frames[f];
      this.render(f, 0);
      frame.robots.forEach((r, i) => {
        const g = this.robots[i];
        if (r.vertex !== undefined) {
          g.dataset.vertex = r.vertex;
          delete g.dataset.edge;
        } else {
          g.dataset.edge = r.edge;
          g.dataset.towards = r.to;
          delete g.dataset.vertex;
        }
        g.dataset.status = r.status;
      });
      const moved = new Set(frame.robots.filter(r => r.arrived).map(r => r.arrived.edge));
      this.paths.forEach((path, e) => path.classList.toggle('moved', moved.has(e)));
      frame.devices.forEach((device, v) => device.exits.forEach((exit, p) =>
        this.portLabels[v][p].classList.toggle('finished', exit.finished)));
      this.slider.value = f;
      this.label.textContent = `${frame.label} (frame ${f} of ${this.last()})`;
      this.eventLine.textContent = frame.event;
      const breaking = frame.breaks.includes(this.animation.claim);
      this.banner.hidden = !breaking;
      this.root.classList.toggle('breaking', breaking);
      this.timeline.forEach((cell, i) => cell.classList.toggle('current', i === f));
      this.showDevice();
    }

    showDevice() {
      const v = this.hovered !== null ? this.hovered : this.selected;
      for (const g of this.svg.querySelectorAll('g.vertex'))
        g.classList.toggle('selected', Number(g.dataset.vertex) === this.selected);
      if (v === null) {
        this.device.innerHTML = '<p class="hint">Hover over or click a vertex to see its device.</p>';
        return;
      }
      const frame = this.frames[this.frame];
      const device = frame.devices[v];
      const marks = this.animation.marks;
      const ports = this.animation.graph.ports[v];
      const portName = p => p === null ? '\u2014' : `port ${p} (to ${ports[p].to})`;
      let html = `<h4>Device at vertex ${v}${v === this.rootVertex() ? ' (root)' : ''}, ${text(frame.label)}</h4>`;
      html += '<table class="exits"><thead><tr><th>port</th><th>to</th><th>departures</th><th>finished</th>' +
              (marks.entered ? '<th>entered</th>' : '') + (marks.vertex_entrance ? '<th>entrance</th>' : '') +
              '</tr></thead><tbody>';
      device.exits.forEach((exit, p) => {
        html += `<tr data-port="${p}"><td>${p}</td><td>${ports[p].to}</td><td class="departures">${exit.departures}</td>` +
                `<td class="finished">${exit.finished ? 'finished' : '\u2014'}</td>` +
                (marks.entered ? `<td>${exit.entered ? 'yes' : '\u2014'}</td>` : '') +
                (marks.vertex_entrance ? `<td>${exit.vertex_entrance ? 'yes' : '\u2014'}</td>` : '') + '</tr>';
      });
      html += '</tbody></table><table class="robots-here"><thead><tr><th>robot</th><th>been here</th>' +
              '<th>original entrance</th><th>last left by</th></tr></thead><tbody>';
      device.robots.forEach((r, i) => {
        html += `<tr data-robot="${i}"><td>r${i}</td><td class="visited">${r.visited ? 'yes' : 'no'}</td>` +
                `<td>${r.visited ? (r.entrance === null ? 'none (root)' : portName(r.entrance)) : '\u2014'}</td>` +
                `<td>${portName(r.last_left)}</td></tr>`;
      });
      this.device.innerHTML = html + '</tbody></table>';
    }

    rootVertex() {
      const root = this.svg.querySelector('g.vertex.root');
      return root ? Number(root.dataset.vertex) : null;
    }

    play() {
      if (this.successor(this.frame) === this.frame) this.show(0);
      this.playing = true;
      this.playButton.textContent = '\u23f8 pause';
      let start = null;
      const tick = now => {
        if (!this.playing) return;
        if (start === null) start = now;
        const a = (now - start) / STEP_MS;
        if (a >= 1) {
          const next = this.successor(this.frame);
          if (next === this.frame) { this.pause(); return; }
          this.show(next);
          start = now;
          if (this.successor(next) === next) { this.pause(); return; }
        } else {
          this.render(this.frame, a);
        }
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    }

    pause() {
      if (!this.playing) return;
      this.playing = false;
      this.playButton.textContent = '\u25b6 play';
      this.render(this.frame, 0);
    }
  }

  const data = JSON.parse(document.getElementById('mrdfs-data').textContent);
  const players = {};
  for (const animation of data.animations) {
    const root = document.getElementById('cx-' + animation.claim);
    if (root) players[animation.claim] = new Player(animation, root);
  }
  window.mrdfs = {data, players, Player};
})();
