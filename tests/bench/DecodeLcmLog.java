// Decodes an lcm-logger log with the Java message types the way lcm-spy does: every class on the
// class path that LCM's type database finds, looked up by the fingerprint the message starts
// with. Prints one JSON object per event in the shape of scripts/decode_lcm_log.py (byte arrays
// summarised by their length, other arrays in full), so that the two decoders can be compared
// event by event.
// Usage: java -cp lcm.jar:swimbench_lcm.jar:. DecodeLcmLog LOG
import java.io.ByteArrayInputStream;
import java.io.DataInputStream;
import java.io.EOFException;
import java.lang.reflect.Array;
import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import lcm.logging.Log;
import lcm.spy.LCMTypeDatabase;

public final class DecodeLcmLog {
  public static void main(String[] args) throws Exception {
    LCMTypeDatabase types = new LCMTypeDatabase();
    Log log = new Log(args[0], "r");
    while (true) {
      Log.Event event;
      try {
        event = log.readNext();
      } catch (EOFException end) {
        break;
      }
      StringBuilder out = new StringBuilder("{\"channel\": ");
      quote(out, event.channel);
      out.append(", \"timestamp\": ").append(event.utime).append(", \"type\": ");
      Class<?> type = event.data.length >= 8 ? types.getClassByFingerprint(fingerprint(event.data)) : null;
      if (type == null) {
        System.out.println(out.append("\"unknown\"}"));
        continue;
      }
      Object message = type.getConstructor(byte[].class).newInstance((Object) event.data);
      quote(out, type.getSimpleName());
      out.append(", \"fields\": {");
      boolean first = true;
      for (Field f : type.getFields()) {
        if (Modifier.isStatic(f.getModifiers())) continue;
        if (!first) out.append(", ");
        first = false;
        quote(out, f.getName());
        out.append(": ");
        value(out, f.get(message));
      }
      out.append("}, \"names\": {");
      names(out, type, message);
      System.out.println(out.append("}}"));
    }
    log.close();
  }

  // A closed set's value by its constant's name, as the Python decoder gives it: the constants
  // named FIELD_VALUE beside an integer field.
  static void names(StringBuilder out, Class<?> type, Object message) throws Exception {
    boolean first = true;
    for (Field f : type.getFields()) {
      Object v = f.get(message);
      if (Modifier.isStatic(f.getModifiers()) || !(v instanceof Byte || v instanceof Short
          || v instanceof Integer || v instanceof Long)) continue;
      String prefix = f.getName().toUpperCase() + "_", name = null;
      boolean constants = false;
      for (Field c : type.getFields()) {
        if (!Modifier.isStatic(c.getModifiers()) || !c.getName().startsWith(prefix)) continue;
        constants = true;
        if (name == null && ((Number) c.get(null)).longValue() == ((Number) v).longValue())
          name = c.getName().substring(prefix.length());
      }
      if (!constants) continue;
      if (!first) out.append(", ");
      first = false;
      quote(out, f.getName());
      out.append(": ");
      quote(out, name != null ? name : "unknown (" + v + ")");
    }
  }

  static long fingerprint(byte[] data) throws Exception {
    return new DataInputStream(new ByteArrayInputStream(data, 0, 8)).readLong();
  }

  static void value(StringBuilder out, Object v) {
    if (v == null) {
      out.append("null");
    } else if (v instanceof String) {
      quote(out, (String) v);
    } else if (v instanceof byte[]) {
      out.append("{\"bytes\": ").append(((byte[]) v).length).append('}');
    } else if (v.getClass().isArray()) {
      int n = Array.getLength(v);
      out.append('[');
      for (int i = 0; i < n; ++i) {
        if (i > 0) out.append(", ");
        value(out, Array.get(v, i));
      }
      out.append(']');
    } else {
      // Double.toString gives NaN and Infinity as Python's json module reads them.
      out.append(v.toString());
    }
  }

  static void quote(StringBuilder out, String s) {
    out.append('"');
    for (char c : s.toCharArray()) {
      if (c == '"' || c == '\\') {
        out.append('\\').append(c);
      } else if (c < 0x20) {
        out.append(String.format("\\u%04x", (int) c));
      } else {
        out.append(c);
      }
    }
    out.append('"');
  }
}
