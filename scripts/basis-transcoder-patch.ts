// Makes three's Basis Universal transcoder glue (three/examples/jsm/libs/basis/basis_transcoder.js)
// run under the editor's CSP, which has no 'unsafe-eval' (issue 15). The glue is an Emscripten
// build with embind, and embind's default build makes two kinds of functions from strings: the
// invoker of every bound C++ function (craftInvokerFunction with createJsInvoker) and the
// method caller of emscripten::val (_emval_get_method_caller), both through
// `newFunc(Function, ...)`. Emscripten has closure versions of both, emitted under
// -sDYNAMIC_EXECUTION=0 (src/lib/libembind.js, src/lib/libemval.js), but building the
// transcoder needs emsdk, which cannot be installed here. So this patch swaps the three
// string-built pieces for closures that do the same steps in the same order, and leaves the
// rest of the glue and the WebAssembly (three's, loaded as is) untouched.
//
// Each replaced piece is checked against its SHA-256 first: if a three upgrade changes it, the
// patch stops and says so, instead of writing a transcoder that may behave differently.
import { createHash } from 'node:crypto';

interface Piece {
  what: string;
  start: string;
  end: string;
  sha256: string;
  replacement: string;
}

/**
 * newFunc, createJsInvoker and craftInvokerFunction (one run of the minified file) become one
 * closure-based craftInvokerFunction. As in the string-built invoker: the exact argument count is
 * checked, `this` and the arguments are turned to wire types (into a destructor list when some
 * type needs one), the C++ invoker is called with the target function first, then the list is
 * run or each type's own destructor is called on its wired value, and the result is turned back.
 */
const invoker: Piece = {
  what: 'embind invokers (newFunc, createJsInvoker, craftInvokerFunction)',
  start: 'function newFunc(constructor,argumentList){',
  end: 'return createNamedFunction(humanName,invokerFn)}',
  sha256: '4d3390c319400b246d4d22dcf2ab128ad790ab4a2583c71d37fc9123d4e9d835',
  replacement: [
    '/* Inbetween: closure-based embind invoker in place of the string-built one (scripts/basis-transcoder-patch.ts) */',
    'function craftInvokerFunction(humanName,argTypes,classType,cppInvokerFunc,cppTargetFunc,isAsync){',
    'var argCount=argTypes.length;',
    'if(argCount<2){throwBindingError("argTypes array size mismatch! Must at least get return value and \'this\' types!")}',
    'var isClassMethodFunc=argTypes[1]!==null&&classType!==null;',
    'var needsDestructorStack=usesDestructorStack(argTypes);',
    'var returns=argTypes[0].name!=="void";',
    'var retType=argTypes[0];',
    'var expectedArgCount=argCount-2;',
    'var firstWired=isClassMethodFunc?1:2;',
    'var ownDestructors=[];',
    'if(!needsDestructorStack){for(var i=firstWired;i<argCount;++i){ownDestructors.push(argTypes[i].destructorFunction)}}',
    'var invokerFn=function(...args){',
    'if(args.length!==expectedArgCount){throwBindingError("function "+humanName+" called with "+args.length+" arguments, expected "+expectedArgCount)}',
    'var destructors=needsDestructorStack?[]:null;',
    'var wired=[cppTargetFunc];',
    'if(isClassMethodFunc){wired.push(argTypes[1]["toWireType"](destructors,this))}',
    'for(var i=0;i<expectedArgCount;++i){wired.push(argTypes[i+2]["toWireType"](destructors,args[i]))}',
    'var rv=cppInvokerFunc(...wired);',
    'if(needsDestructorStack){runDestructors(destructors)}',
    'else{for(var j=0;j<ownDestructors.length;++j){if(ownDestructors[j]!==null){ownDestructors[j](wired[j+1])}}}',
    'if(returns){return retType["fromWireType"](rv)}',
    '};',
    'return createNamedFunction(humanName,invokerFn)}',
  ].join('\n'),
};

/**
 * The body of _emval_get_method_caller that writes and evaluates a function becomes a closure:
 * it reads each argument from the packed list, calls `new func(...)` (kind 1), `func.call(obj,
 * ...)` (kind 0) or `func.call(...)` (otherwise), and hands back the result unless it is void.
 */
const methodCaller: Piece = {
  what: 'emval method caller (_emval_get_method_caller)',
  start: 'argCount--;var functionBody=',
  end: 'var invokerFunction=newFunc(Function,params)(...args);',
  sha256: 'eb6956078b76ff315b684ac6b4adf69b6ada9f103cb0705eed379c37f030fac3',
  replacement: [
    'argCount--;',
    '/* Inbetween: closure-based method caller in place of the string-built one (scripts/basis-transcoder-patch.ts) */',
    'var invokerFunction=(obj,func,destructorsRef,args)=>{',
    'var argN=new Array(argCount);var offset=0;',
    'for(var i=0;i<argCount;++i){argN[i]=types[i].readValueFromPointer(args+offset);offset+=types[i]["argPackAdvance"]}',
    'var rv=kind===1?Reflect.construct(func,argN):kind===0?func.call(obj,...argN):func.call(...argN);',
    'if(!retType.isVoid){return emval_returnValue(retType,destructorsRef,rv)}',
    '};',
  ].join('\n'),
};

const PIECES = [invoker, methodCaller];

const sha256 = (text: string) => createHash('sha256').update(text).digest('hex');

function only(source: string, needle: string, from: number, what: string): number {
  const at = source.indexOf(needle, from);
  if (at < 0) throw new Error(`basis_transcoder.js: ${what}: "${needle}" not found; three's transcoder changed, review scripts/basis-transcoder-patch.ts`);
  if (source.indexOf(needle, at + 1) >= 0) throw new Error(`basis_transcoder.js: ${what}: "${needle}" found more than once; review scripts/basis-transcoder-patch.ts`);
  return at;
}

/** The pieces' SHA-256 as found in `source` (for the patch's own check and its test). */
export function pieceHashes(source: string): Record<string, string> {
  const out: Record<string, string> = {};
  for (const p of PIECES) {
    const a = only(source, p.start, 0, p.what);
    const b = only(source, p.end, a, p.what) + p.end.length;
    out[p.what] = sha256(source.slice(a, b));
  }
  return out;
}

/** `source` (three's basis_transcoder.js) with its string-built functions replaced by closures. */
export function patchBasisTranscoder(source: string): string {
  let out = source;
  for (const p of PIECES) {
    const a = only(out, p.start, 0, p.what);
    const b = only(out, p.end, a, p.what) + p.end.length;
    const found = sha256(out.slice(a, b));
    if (found !== p.sha256) {
      throw new Error(`basis_transcoder.js: ${p.what} is not the code this patch was written for (SHA-256 ${found}); three's transcoder changed, review scripts/basis-transcoder-patch.ts`);
    }
    out = out.slice(0, a) + p.replacement + out.slice(b);
  }
  const left = stringEvaluation(out);
  if (left.length > 0) throw new Error(`basis_transcoder.js: still evaluates strings after the patch: ${left.join('; ')}`);
  return `${HEADER}\n${out}`;
}

const HEADER = [
  '/*',
  ' * Basis Universal transcoder glue from three.js (examples/jsm/libs/basis/basis_transcoder.js),',
  ' * Apache License 2.0 (LICENSE beside this file). Patched by Inbetween: embind\'s string-built',
  ' * functions replaced by closures so that it runs without \'unsafe-eval\'. Do not edit: made by',
  ' * `npm run vendor:basis` (scripts/patch-basis-transcoder.ts).',
  ' */',
].join('\n');

/**
 * Where `source` makes code from a string: eval, the Function constructor (called directly or
 * through embind's newFunc), or a timer given a string. Empty when there is none.
 */
export function stringEvaluation(source: string): string[] {
  const found: string[] = [];
  const patterns: [RegExp, string][] = [
    [/\beval\s*\(/g, 'eval('],
    [/\bnew\s+Function\b/g, 'new Function'],
    [/(?<![\w$.])Function\s*\(/g, 'Function('],
    [/\bnewFunc\s*\(\s*Function\b/g, 'newFunc(Function'],
    [/\b(?:setTimeout|setInterval)\s*\(\s*["'`]/g, 'a timer given a string'],
  ];
  for (const [re, name] of patterns) {
    for (const m of source.matchAll(re)) found.push(`${name} at character ${m.index}`);
  }
  return found;
}
