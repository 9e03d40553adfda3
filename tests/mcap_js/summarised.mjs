// JSON of a decoded message for the checkers' "first TOPIC:" lines: a byte array (or any typed
// array) is shortened to its length and sum, a bigint written as text.
export function summarised(value) {
  return JSON.stringify(value, (key, v) => {
    if (typeof v === "bigint") return v.toString();
    if (ArrayBuffer.isView(v)) {
      let sum = 0;
      for (const x of v) sum += Number(x);
      return { length: v.length, sum };
    }
    return v;
  });
}
