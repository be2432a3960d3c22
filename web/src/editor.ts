// The code editor: CodeMirror 6 with the compiler's diagnostics, quick fixes, hover, completion
// and signature help, all from the WebAssembly ide layer (the language server's code).
import { autocompletion, type CompletionContext, type CompletionResult } from '@codemirror/autocomplete';
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { bracketMatching, HighlightStyle, indentOnInput, StreamLanguage, syntaxHighlighting } from '@codemirror/language';
import { lintGutter, setDiagnostics, type Diagnostic as CmDiagnostic } from '@codemirror/lint';
import { EditorState, StateEffect, StateField, type Text } from '@codemirror/state';
import { EditorView, highlightActiveLine, hoverTooltip, keymap, lineNumbers, showTooltip, type Tooltip } from '@codemirror/view';
import { tags } from '@lezer/highlight';
import type { Compiler, Diagnostic, LightFieldKinds, Position, SignatureHelp, Vocabulary } from './compiler';

// LSP position (0-based line, UTF-16 column) to a CodeMirror offset (UTF-16), clamped.
export function offsetOf(doc: Text, p: Position): number {
  const line = doc.line(Math.min(Math.max(p.line + 1, 1), doc.lines));
  return Math.min(line.from + p.character, line.to);
}
export function positionOf(doc: Text, offset: number): Position {
  const line = doc.lineAt(offset);
  return { line: line.number - 1, character: offset - line.from };
}

// Highlighting only (the compiler's lexer decides what is valid): comments, numbers, and the
// words of the compiler's own vocabulary (vocabulary.def, from the WebAssembly module): keywords,
// type names, and names with a prefix the library reserves (library functions and constants).
export function lightshopSyntax(vocabulary: Vocabulary) {
  const keywords = new Set([...vocabulary.keywords, ...vocabulary.reservedKeywords]);
  const types = new Set([...vocabulary.types, ...vocabulary.otherTypes]);
  const library = (w: string) => vocabulary.reservedPrefixes.some(({ prefix, capital }) =>
    w.length > prefix.length && w.startsWith(prefix) && (!capital || /[A-Z]/.test(w.charAt(prefix.length))));
  return StreamLanguage.define({
    token(stream) {
      if (stream.match('//')) { stream.skipToEnd(); return 'comment'; }
      if (stream.match('/*')) {
        while (!stream.eol()) { if (stream.match('*/')) return 'comment'; stream.next(); }
        return 'comment';
      }
      if (stream.match(/^[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?|^\.[0-9]+/)) return 'number';
      if (stream.match(/^[A-Za-z_][A-Za-z0-9_]*/)) {
        const w = stream.current();
        if (keywords.has(w)) return 'keyword';
        if (types.has(w)) return 'typeName';
        if (library(w)) return 'variableName.function';
        return 'variableName';
      }
      stream.next();
      return null;
    },
  });
}
const highlight = HighlightStyle.define([
  { tag: tags.comment, color: '#6a9955' },
  { tag: tags.number, color: '#b5cea8' },
  { tag: tags.keyword, color: '#c586c0' },
  { tag: tags.typeName, color: '#4ec9b0' },
  { tag: tags.function(tags.variableName), color: '#dcdcaa' },
]);

export interface EditorContext {
  compiler: Compiler;
  scene(): string;
  kinds(): LightFieldKinds;
  onChange(text: string): void;
}

export function diagnosticsFor(doc: Text, diagnostics: Diagnostic[]): CmDiagnostic[] {
  const out: CmDiagnostic[] = [];
  for (const d of diagnostics) {
    if (d.file !== 'program') continue;
    const from = offsetOf(doc, d.from);
    const to = Math.max(from, offsetOf(doc, d.to));
    const notes = d.notes.map((n) => n.message).join('\n');
    out.push({
      from, to,
      severity: d.severity === 'note' ? 'info' : d.severity,
      source: d.code,
      message: notes ? `${d.message}\n${notes}` : d.message,
      actions: d.fixes.map((fix) => ({
        name: fix.title,
        apply(view: EditorView) {
          view.dispatch({
            changes: fix.edits.map((e) => ({ from: offsetOf(view.state.doc, e.from), to: offsetOf(view.state.doc, e.to), insert: e.text })),
          });
        },
      })),
    });
  }
  return out;
}

// Signature help (`ide::signature_help`), as an editor with a language server shows it: opened by
// typing `(` or `,` (or Ctrl-Shift-Space), following the cursor through the call's arguments with
// the active parameter in bold, closed when the cursor leaves the call or on Escape.
const openSignature = StateEffect.define<boolean>();

function signatureDom(help: SignatureHelp): HTMLElement {
  const dom = document.createElement('div');
  dom.className = 'ls-signature';
  const s = help.signatures[Math.min(Math.max(help.activeSignature, 0), help.signatures.length - 1)];
  const label = document.createElement('pre');
  // Parameter ranges are byte offsets into the UTF-8 label.
  const bytes = new TextEncoder().encode(s.label);
  const text = (from: number, to: number) => new TextDecoder().decode(bytes.subarray(from, to));
  const active = s.parameters[help.activeParameter];
  if (active) {
    label.append(text(0, active[0]));
    const b = document.createElement('b');
    b.textContent = text(active[0], active[1]);
    label.append(b, text(active[1], bytes.length));
  } else {
    label.textContent = s.label;
  }
  dom.appendChild(label);
  if (help.signatures.length > 1) {
    const more = document.createElement('span');
    more.className = 'ls-signature-count';
    more.textContent = `${help.activeSignature + 1} of ${help.signatures.length} overloads`;
    dom.appendChild(more);
  }
  if (s.documentation) {
    const doc = document.createElement('p');
    doc.textContent = s.documentation.replace(/`/g, '');
    dom.appendChild(doc);
  }
  return dom;
}

function signatureHelp(ctx: EditorContext) {
  const field = StateField.define<Tooltip | null>({
    create: () => null,
    update(value, tr) {
      let open = value !== null;
      for (const e of tr.effects) if (e.is(openSignature)) open = e.value;
      if (!open && tr.docChanged && tr.isUserEvent('input')) {
        tr.changes.iterChanges((_a, _b, _c, _d, inserted) => { if (/[(,]/.test(inserted.toString())) open = true; });
      }
      if (!open) return null;
      if (value && !tr.docChanged && !tr.selection && !tr.effects.length) return value;
      const sel = tr.state.selection.main;
      if (!sel.empty) return null;
      const help = ctx.compiler.signatureHelp(tr.state.doc.toString(), ctx.scene(), ctx.kinds(), positionOf(tr.state.doc, sel.head));
      if (!help || !help.signatures.length) return null;
      return { pos: sel.head, above: true, create: () => ({ dom: signatureDom(help) }) };
    },
    provide: (f) => showTooltip.from(f),
  });
  const keys = keymap.of([
    { key: 'Mod-Shift-Space', run: (view) => { view.dispatch({ effects: openSignature.of(true) }); return true; } },
    {
      key: 'Escape',
      run: (view) => {
        if (!view.state.field(field)) return false;
        view.dispatch({ effects: openSignature.of(false) });
        return true;
      },
    },
  ]);
  return [field, keys];
}

export function createEditor(parent: HTMLElement, text: string, ctx: EditorContext): EditorView {
  const hover = hoverTooltip((view, pos) => {
    const h = ctx.compiler.hover(view.state.doc.toString(), ctx.scene(), ctx.kinds(), positionOf(view.state.doc, pos));
    if (!h || !h.markdown) return null;
    return {
      pos: offsetOf(view.state.doc, h.from),
      end: offsetOf(view.state.doc, h.to),
      above: true,
      create() {
        const dom = document.createElement('div');
        dom.className = 'ls-hover';
        // The ide layer's markdown: fenced code blocks and paragraphs, shown as text.
        for (const block of h.markdown.split(/\n\n+/)) {
          const fenced = /^```[a-z]*\n([\s\S]*?)\n```$/.exec(block);
          const el = document.createElement(fenced ? 'pre' : 'p');
          el.textContent = fenced ? fenced[1] : block.replace(/`/g, '');
          dom.appendChild(el);
        }
        return { dom };
      },
    };
  });
  const complete = (context: CompletionContext): CompletionResult | null => {
    const word = context.matchBefore(/[A-Za-z_][A-Za-z0-9_]*/);
    if (!word && !context.explicit) return null;
    const c = ctx.compiler.complete(context.state.doc.toString(), ctx.scene(), ctx.kinds(), positionOf(context.state.doc, context.pos));
    const typeOf: Record<string, string> = {
      keyword: 'keyword', type: 'type', function: 'function', variable: 'variable', constant: 'constant',
      parameter: 'variable', field: 'property', scene: 'namespace',
    };
    return {
      from: offsetOf(context.state.doc, c.from),
      to: offsetOf(context.state.doc, c.to),
      options: c.items.map((item) => ({
        label: item.label,
        type: typeOf[item.kind] ?? 'text',
        detail: item.detail,
        info: item.documentation || undefined,
        boost: -Number.parseInt(item.sortText, 10) || 0,
      })),
      filter: true,
    };
  };
  return new EditorView({
    parent,
    state: EditorState.create({
      doc: text,
      extensions: [
        lineNumbers(), history(), highlightActiveLine(), bracketMatching(), indentOnInput(),
        lightshopSyntax(ctx.compiler.vocabulary()), syntaxHighlighting(highlight), lintGutter(), hover,
        autocompletion({ override: [complete] }), signatureHelp(ctx),
        keymap.of([...defaultKeymap, ...historyKeymap, indentWithTab]),
        EditorView.updateListener.of((u) => { if (u.docChanged) ctx.onChange(u.state.doc.toString()); }),
        EditorView.theme({}, { dark: true }),
      ],
    }),
  });
}

export function showDiagnostics(view: EditorView, diagnostics: Diagnostic[]) {
  view.dispatch(setDiagnostics(view.state, diagnosticsFor(view.state.doc, diagnostics)));
}
