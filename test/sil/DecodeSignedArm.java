// Decodes the first ARM seen on the bus with the project's Java types, as lcm-spy does (by its
// fingerprint): the signed envelope is an ordinary nested field. Prints it and exits 0; 1 after 20 s.
// Usage: java -cp lcm.jar:biped_lcm_types.jar DecodeSignedArm.java
import lcm.lcm.LCM;
import lcm.lcm.LCMDataInputStream;
import lcm.lcm.LCMSubscriber;

public class DecodeSignedArm {
  public static void main(String[] args) throws Exception {
    LCM lcm = new LCM();
    final Object done = new Object();
    final String[] seen = {null};
    lcm.subscribe("ARM", new LCMSubscriber() {
      public void messageReceived(LCM l, String channel, LCMDataInputStream in) {
        try {
          biped_lcm.arm_command_t m = new biped_lcm.arm_command_t(in);
          StringBuilder mac = new StringBuilder();
          for (int i = 0; i < 4; ++i) mac.append(String.format("%02x", m.auth.mac[i]));
          synchronized (done) {
            seen[0] = "action " + m.action + ", key id " + m.auth.key_id + ", sender " + m.auth.sender_id +
                      ", timestamp_us " + m.auth.timestamp_us + ", mac " + mac + "...";
            done.notify();
          }
        } catch (java.io.IOException e) {
          System.out.println("decode failed: " + e);
        }
      }
    });
    synchronized (done) {
      if (seen[0] == null) done.wait(20000);
    }
    System.out.println(seen[0] == null ? "no ARM decoded" : "decoded ARM: " + seen[0]);
    System.exit(seen[0] == null ? 1 : 0);
  }
}
